cmake_minimum_required(VERSION 3.8)
project(throw_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/GripperCommand.msg"
  "msg/ThrowOutcome.msg"
  "msg/TrackedObject.msg"
  "msg/WorldModel.msg"
  "srv/GetWorldModel.srv"
  "srv/PlanThrow.srv"
  "srv/StartEpisode.srv"
  "action/ThrowObject.action"
  DEPENDENCIES std_msgs geometry_msgs builtin_interfaces action_msgs
)

ament_export_dependencies(rosidl_default_runtime)

if(BUILD_TESTING)
  find_package(ament_cmake_pytest REQUIRED)
  # Runs with the generated Python types of this build (colcon test sources the
  # package's install space). Each test module sets its own ROS_DOMAIN_ID.
  ament_add_pytest_test(test_interfaces test/test_interfaces.py
    TIMEOUT 60
  )
endif()

ament_package()
