# Waiting for a predictable moment to throw at a moving basket (issue 13 item 3):
# throw_core.basket_wait, used by the training env (ThrowEnv(wait=True), evaluate --wait) and the
# policy node (basket_wait parameter). Not in the configuration hash of the models' cards.
# Figures chosen, not fitted: against config/basket_motion.yaml's hand basket (cruises 0.6-3 s,
# manoeuvres >= 0.25 s) and perception's basket noise (3-4 mm per detection, 30 Hz).
watch:
  memory: 20.0            # s of cruises and manoeuvres remembered
  break_window: 0.2       # s: the newest samples whose mean residual ends a steady stretch ...
  break_tolerance: 0.004  # m ... when it is this far off the stretch's line (3 mm noise / 6 samples: 1.2 mm)
  restart: 0.1            # s of samples a new stretch starts with after a break
  min_cruise: 0.4         # s: a shorter stretch is part of a manoeuvre, not a cruise
rule:
  wait_max: 6.0           # s: the longest wait (hand: up to a 3 s cruise + a 2 s dwell + manoeuvres)
  # s between two requests that makes the later one a new throw's, its wait from 0. One throw's
  # requests come a retry (0.1 s) apart, its two decisions (executor refine_lead) under ~1 s
  # apart: they share one wait; the next throw's first request follows a pick of 3 s or more.
  new_throw_gap: 2.0
  at_bound: throw         # throw (as it is) | refuse (unpredictable_basket, saying why)
  min_observed: 1.0       # s watched before any decision
  min_age: 0.3            # s steady before the velocity is trusted (9 samples: ~1 cm/s)
  early_max: 0.6          # s: "early in a cruise" (hand: every cruise lasts 0.6 s at least)
  early_after: 1          # completed moving cruises seen before "early" throws (0: the first after a start)
  # s: "early" throws only when the landing is at most this far ahead (the env's 1.2 s at decision
  # lead 0; the stack's ~2.3 s outlasts many a cruise and every run of a fast to-and-fro basket)
  early_horizon_max: 1.3
  # a basket moving (or manoeuvring) within confined_span m per axis for confined_window s: aimed
  # at where it stays, at rest (a to-and-fro path shortened to a few cm; basket radius 0.14 m)
  confined_window: 3.0    # s: a basket going one way at 0.02 m/s (standing) or more leaves the span
  confined_span: 0.06     # m
  # and it turned back at least confined_turns times in the window, each by confined_turn_back m
  # along its widest axis: it goes to and fro (the to-and-fro path, too, needs two reversals).
  # One that stood, or turned once, and has just set off is within the span too, but leaving.
  confined_turns: 2
  confined_turn_back: 0.008  # m: ~6 sigma of 3 mm detection noise averaged over 5 samples
  # runs shorter than the horizon: throw early in one (true) or wait for the path (false)
  periodic_early: false
  # s: a basket seen to manoeuvre irregularly (a stop, a turn off its line, a speed change: not
  # a to-and-fro basket) is thrown after this where the rule would wait for it to set off or for
  # an early moment in a cruise (hand, env, 500 throws: 80.2 / 72.8 % against 78.4 / 72.6 %
  # waiting up to 6 s, truth / tracker, and 0.9 s of wait on average against 5.5 s; to and fro
  # 90.4 / 90.4 against 90.8 / 89.2; results/refine/README.md, "Session 22")
  irregular_wait_max: 0.0
  steady_age: 3.0         # s steady: longer than any hand cruise, taken as a straight basket
  stand_speed: 0.02       # m/s: slower is standing
  period_tolerance: 0.15  # share two completed cruises may differ by and count as a fixed run
  release_time: 0.6       # s: the release time assumed for the horizon (sac_motion: median 0.58)
# The env's model of what the node sees (ThrowEnv wait): the basket's positions at this rate with
# this noise (per axis), asked every decision_period (the executor's decision_retry_wait).
env:
  rate: 30.0
  position_std: 0.003
  decision_period: 0.1
  history: 1.0            # s the standing basket is watched before it moves
