cmake_minimum_required(VERSION 3.0.2)
project(robot_nlu)

# Our messages use only built-in field types, so message_generation is the only
# component needed at build time; std_msgs is a run-time dependency (topics).
find_package(catkin REQUIRED COMPONENTS message_generation rospy)

catkin_python_setup()

add_message_files(FILES
  Slot.msg
  Command.msg
)

add_service_files(FILES
  Parse.srv
)

generate_messages()

catkin_package(
  CATKIN_DEPENDS message_runtime rospy std_msgs
)

file(GLOB ROBOT_NLU_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/*)
if(ROBOT_NLU_SCRIPTS)
  catkin_install_python(PROGRAMS ${ROBOT_NLU_SCRIPTS}
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  )
endif()

install(DIRECTORY launch config models
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
