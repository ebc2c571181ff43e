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

# The Python the nodes run under, whoever starts them (src/robot_nlu/interpreter.py reads it):
# the package's venv where `make setup` made one, else the Python catkin builds with.
# -DROBOT_NLU_PYTHON=... chooses another. Not cached: a venv made after the first build is found.
if(NOT ROBOT_NLU_PYTHON)
  if(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(ROBOT_NLU_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  else()
    set(ROBOT_NLU_PYTHON "${PYTHON_EXECUTABLE}")
  endif()
endif()
file(WRITE "${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/interpreter" "${ROBOT_NLU_PYTHON}\n")
install(FILES "${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/interpreter"
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Message types of packages a platform may lack (Debian has neither smach_msgs nor sound_play):
# smach_viewer's, so that `rostopic echo .../smach/container_status` decodes, and sound_play's,
# so that the executive can speak through sound_play. The same definitions (cmake/PKG/), made
# into Python by genpy, so the md5sums are the ROS 1 ones; where the package is installed it
# is used and nothing is made.
function(robot_nlu_python_messages pkg)
  find_package(${pkg} QUIET)
  if(${pkg}_FOUND)
    return()
  endif()
  set(src "${PROJECT_SOURCE_DIR}/cmake/${pkg}")
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/${pkg}_msg")
  set(py "${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION}/${pkg}")
  file(GLOB msgs "${src}/*.msg")
  file(GLOB actions "${src}/*.action")
  set(commands COMMAND ${CMAKE_COMMAND} -E make_directory "${py}/msg" "${gen}"
               COMMAND ${CMAKE_COMMAND} -E touch "${py}/__init__.py")
  foreach(action ${actions})
    get_filename_component(name ${action} NAME_WE)
    list(APPEND commands COMMAND ${CATKIN_ENV} ${PYTHON_EXECUTABLE} ${GENACTION_BIN} -o "${gen}" ${action})
    foreach(part Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      list(APPEND msgs "${gen}/${name}${part}.msg")
    endforeach()
  endforeach()
  set(outputs "${py}/__init__.py" "${py}/msg/__init__.py")
  foreach(msg ${msgs})
    get_filename_component(name ${msg} NAME_WE)
    list(APPEND outputs "${py}/msg/_${name}.py")
    list(APPEND commands COMMAND ${CATKIN_ENV} ${PYTHON_EXECUTABLE} ${GENMSG_PY_BIN} ${msg} -p ${pkg}
      -I${pkg}:${src} -I${pkg}:${gen} -Istd_msgs:${std_msgs_DIR}/../msg
      -Iactionlib_msgs:${actionlib_msgs_DIR}/../msg -o "${py}/msg")
  endforeach()
  file(GLOB definitions "${src}/*")
  add_custom_command(OUTPUT ${outputs}
    ${commands}
    COMMAND ${CATKIN_ENV} ${PYTHON_EXECUTABLE} ${GENMSG_PY_BIN} --initpy -p ${pkg} -o "${py}/msg"
    DEPENDS ${definitions} ${GENMSG_PY_BIN}
    COMMENT "Generating ${pkg} messages for Python (the platform has no ${pkg} package)")
  add_custom_target(${PROJECT_NAME}_${pkg}_messages ALL DEPENDS ${outputs})
  install(DIRECTORY "${py}" DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})
endfunction()
robot_nlu_python_messages(smach_msgs)
robot_nlu_python_messages(sound_play)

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
