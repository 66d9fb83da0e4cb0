# Procedural objects: python -m throw_core.procedural --seed 1000 --count 20 --set unseen
# (generated; do not edit: a test regenerates it and compares). The first 20 of the held-out
# set (config/objects_procedural_test.yaml, the same seed): the full-stack evaluation's
# procedural objects, unknown to perception:
#     ros2 run throw_bringup evaluate --algo sac_objects --objects config/objects_procedural_stack.yaml
objects:
  proc1000_0000_sphere:
    set: unseen
    shape_class: sphere
    mass: 0.0391
    com_offset: [0.0, 0.0, 0.0]
    friction: 0.9487
    restitution: 0.063
    rolling_friction: 0.0012
    spinning_friction: 0.001
    colour: [0.278, 0.5599, 0.7734, 1.0]
    shapes:
    - {type: sphere, radius: 0.0392}
  proc1000_0001_box:
    set: unseen
    shape_class: box
    mass: 0.0105
    com_offset: [0.0012, 0.0017, -0.0065]
    friction: 0.2668
    restitution: 0.2626
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.576, 0.6906, 0.5192, 1.0]
    shapes:
    - type: box
      size: [0.0493, 0.0202, 0.1195]
  proc1000_0002_long:
    set: unseen
    shape_class: long
    mass: 0.1077
    com_offset: [-0.0096, 0.0, 0.0]
    friction: 0.5415
    restitution: 0.4328
    rolling_friction: 0.0013
    spinning_friction: 0.001
    colour: [0.7396, 0.4266, 0.4512, 1.0]
    shapes:
    - type: cylinder
      radius: 0.0288
      length: 0.1057
      rpy: [0.0, 1.5708, 0.0]
  proc1000_0003_compound:
    set: unseen
    shape_class: compound
    mass: 0.5504
    com_offset: [0.0018, -0.0065, -0.0054]
    friction: 0.328
    restitution: 0.2932
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.6889, 0.5205, 0.2865, 1.0]
    shapes:
    - {type: cylinder, radius: 0.044, length: 0.1292}
    - type: cylinder
      radius: 0.0135
      length: 0.0416
      position: [0.0, 0.0, 0.0854]
  proc1000_0004_compound:
    set: unseen
    shape_class: compound
    mass: 0.0621
    com_offset: [0.0055, 0.002, 0.0058]
    friction: 0.2099
    restitution: 0.0887
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.162, 0.26, 0.4063, 1.0]
    shapes:
    - {type: cylinder, radius: 0.0359, length: 0.0843}
    - type: cylinder
      radius: 0.0199
      length: 0.0326
      position: [0.0, 0.0, 0.0584]
  proc1000_0005_cylinder:
    set: unseen
    shape_class: cylinder
    mass: 0.319
    com_offset: [-0.0008, 0.0032, 0.012]
    friction: 0.5487
    restitution: 0.3922
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.3573, 0.5127, 0.5884, 1.0]
    shapes:
    - {type: cylinder, radius: 0.0201, length: 0.2162}
  proc1000_0006_box:
    set: unseen
    shape_class: box
    mass: 0.0358
    com_offset: [0.0084, 0.0031, -0.0012]
    friction: 0.3155
    restitution: 0.6674
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.2757, 0.4308, 0.9419, 1.0]
    shapes:
    - type: box
      size: [0.0896, 0.034, 0.0194]
  proc1000_0007_box:
    set: unseen
    shape_class: box
    mass: 0.07
    com_offset: [0.0195, 0.0017, 0.0077]
    friction: 0.4537
    restitution: 0.0958
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.3797, 0.2493, 0.8002, 1.0]
    shapes:
    - type: box
      size: [0.241, 0.0229, 0.1269]
  proc1000_0008_compound:
    set: unseen
    shape_class: compound
    mass: 0.0729
    com_offset: [0.004, -0.0028, 0.0061]
    friction: 0.5193
    restitution: 0.1494
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.3924, 0.9175, 0.3148, 1.0]
    shapes:
    - {type: cylinder, radius: 0.0311, length: 0.1854}
    - type: cylinder
      radius: 0.0166
      length: 0.0422
      position: [0.0, 0.0, 0.1138]
  proc1000_0009_box:
    set: unseen
    shape_class: box
    mass: 0.1426
    com_offset: [-0.0002, -0.0046, 0.0083]
    friction: 0.6299
    restitution: 0.7476
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.887, 0.6783, 0.6013, 1.0]
    shapes:
    - type: box
      size: [0.0932, 0.0666, 0.1805]
  proc1000_0010_cylinder:
    set: unseen
    shape_class: cylinder
    mass: 0.2933
    com_offset: [0.0015, -0.0035, 0.0104]
    friction: 0.3443
    restitution: 0.6088
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.8459, 0.4917, 0.5631, 1.0]
    shapes:
    - {type: cylinder, radius: 0.033, length: 0.1048}
  proc1000_0011_box:
    set: unseen
    shape_class: box
    mass: 0.0722
    com_offset: [-0.0103, -0.0031, -0.0045]
    friction: 0.351
    restitution: 0.0678
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.6403, 0.766, 0.4523, 1.0]
    shapes:
    - type: box
      size: [0.1886, 0.041, 0.0992]
  proc1000_0012_cylinder:
    set: unseen
    shape_class: cylinder
    mass: 0.0297
    com_offset: [-0.0075, 0.0048, 0.0047]
    friction: 0.3377
    restitution: 0.1796
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.921, 0.4429, 0.7037, 1.0]
    shapes:
    - {type: cylinder, radius: 0.044, length: 0.0536}
  proc1000_0013_box:
    set: unseen
    shape_class: box
    mass: 0.4694
    com_offset: [-0.0022, -0.0088, -0.0089]
    friction: 0.9405
    restitution: 0.13
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.3353, 0.4528, 0.3408, 1.0]
    shapes:
    - type: box
      size: [0.174, 0.1142, 0.1082]
  proc1000_0014_box:
    set: unseen
    shape_class: box
    mass: 0.0133
    com_offset: [-0.0022, 0.0008, 0.0025]
    friction: 0.9357
    restitution: 0.1395
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.5533, 0.9493, 0.4299, 1.0]
    shapes:
    - type: box
      size: [0.0397, 0.0357, 0.0336]
  proc1000_0015_box:
    set: unseen
    shape_class: box
    mass: 0.199
    com_offset: [-0.0006, -0.0054, 0.0121]
    friction: 0.2645
    restitution: 0.0885
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.3311, 0.8167, 0.7902, 1.0]
    shapes:
    - type: box
      size: [0.0978, 0.0654, 0.1654]
  proc1000_0016_compound:
    set: unseen
    shape_class: compound
    mass: 0.1579
    com_offset: [-0.0009, -0.0012, 0.0209]
    friction: 0.9508
    restitution: 0.1805
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.4113, 0.6272, 0.6493, 1.0]
    shapes:
    - {type: cylinder, radius: 0.0374, length: 0.1951}
    - type: cylinder
      radius: 0.015
      length: 0.0459
      position: [0.0, 0.0, 0.1205]
  proc1000_0017_box:
    set: unseen
    shape_class: box
    mass: 0.1215
    com_offset: [0.0059, 0.0036, -0.0008]
    friction: 0.7312
    restitution: 0.2956
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.1278, 0.4628, 0.8782, 1.0]
    shapes:
    - type: box
      size: [0.1589, 0.056, 0.0168]
  proc1000_0018_box:
    set: unseen
    shape_class: box
    mass: 0.152
    com_offset: [-0.0072, 0.0066, -0.0003]
    friction: 0.5435
    restitution: 0.41
    rolling_friction: 0.001
    spinning_friction: 0.001
    colour: [0.7277, 0.1377, 0.8538, 1.0]
    shapes:
    - type: box
      size: [0.1909, 0.1128, 0.0168]
  proc1000_0019_long:
    set: unseen
    shape_class: long
    mass: 0.0225
    com_offset: [-0.0111, 0.0, 0.0]
    friction: 0.621
    restitution: 0.1755
    rolling_friction: 0.0008
    spinning_friction: 0.001
    colour: [0.3586, 0.4847, 0.2768, 1.0]
    shapes:
    - type: capsule
      radius: 0.0221
      length: 0.0937
      rpy: [0.0, 1.5708, 0.0]
