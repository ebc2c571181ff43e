cmake_minimum_required(VERSION 3.0.2)
project(robot_nlu)

find_package(catkin REQUIRED COMPONENTS actionlib_msgs message_generation rospy std_msgs)

catkin_python_setup()

add_message_files(FILES
  Slot.msg
  Command.msg
)

add_service_files(FILES
  Parse.srv
  Split.srv
  Classify.srv
  CheckOther.srv
  FillSlots.srv
  Execute.srv
)

add_action_files(FILES
  Execute.action
)

generate_messages(DEPENDENCIES actionlib_msgs std_msgs)

catkin_package(
  CATKIN_DEPENDS actionlib_msgs message_runtime rospy std_msgs
)

file(GLOB ROBOT_NLU_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/*)
if(ROBOT_NLU_SCRIPTS)
  catkin_install_python(PROGRAMS ${ROBOT_NLU_SCRIPTS}
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  )
endif()

# `catkin_make run_tests`: the service and executive integration tests on rostest's own master.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/nlu_server.test)
  add_rostest(test/rostest/executive.test)
endif()

install(DIRECTORY launch config models data
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
