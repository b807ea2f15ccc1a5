# vtr's own ROS 1 messages, services and actions (ros/msg, ros/srv, ros/action), generated
# without catkin: genaction turns each .action into its seven .msg files, gencpp each .msg and
# .srv into a header under ${VTR_ROS_GEN}/include/vtr_msgs/. Debian's generators run on
# Debian's Python (/usr/bin/python3: a python3 first on PATH may lack genmsg).
#   vtr_ros_messages(TARGET vtr_msgs_gen PACKAGE vtr_msgs MSG ... SRV ... ACTION ...)

function(vtr_ros_messages)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE" "MSG;SRV;ACTION;DEPENDS" ${ARGN})
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/gen")
  set(inc "${gen}/include/${ARG_PACKAGE}")
  set(action_msg_dir "${gen}/action_msg")
  set(includes -I${ARG_PACKAGE}:${CMAKE_CURRENT_SOURCE_DIR}/msg -I${ARG_PACKAGE}:${action_msg_dir})
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND includes -I${dep}:/usr/share/${dep}/msg)
  endforeach()
  set(all_msgs "")
  foreach(m IN LISTS ARG_MSG)
    list(APPEND all_msgs "${CMAKE_CURRENT_SOURCE_DIR}/msg/${m}.msg")
  endforeach()
  set(headers "")
  foreach(a IN LISTS ARG_ACTION)
    set(outs "")
    foreach(suffix Action ActionGoal ActionResult ActionFeedback Goal Result Feedback)
      list(APPEND outs "${action_msg_dir}/${a}${suffix}.msg")
    endforeach()
    add_custom_command(
      OUTPUT ${outs}
      COMMAND ${VTR_ROS_PYTHON} /usr/lib/actionlib_msgs/genaction.py
              ${CMAKE_CURRENT_SOURCE_DIR}/action/${a}.action -o ${action_msg_dir} > /dev/null
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/action/${a}.action
      COMMENT "genaction ${a}.action")
    list(APPEND all_msgs ${outs})
  endforeach()
  foreach(msg IN LISTS all_msgs)
    get_filename_component(name "${msg}" NAME_WE)
    add_custom_command(
      OUTPUT "${inc}/${name}.h"
      COMMAND ${VTR_ROS_PYTHON} /usr/lib/gencpp/gen_cpp.py ${msg} -p ${ARG_PACKAGE} -o ${inc}
              -e /usr/share/gencpp ${includes}
      DEPENDS ${all_msgs}
      COMMENT "gencpp ${name}")
    list(APPEND headers "${inc}/${name}.h")
  endforeach()
  foreach(s IN LISTS ARG_SRV)
    set(srv "${CMAKE_CURRENT_SOURCE_DIR}/srv/${s}.srv")
    add_custom_command(
      OUTPUT "${inc}/${s}.h" "${inc}/${s}Request.h" "${inc}/${s}Response.h"
      COMMAND ${VTR_ROS_PYTHON} /usr/lib/gencpp/gen_cpp.py ${srv} -p ${ARG_PACKAGE} -o ${inc}
              -e /usr/share/gencpp ${includes}
      DEPENDS ${srv} ${all_msgs}
      COMMENT "gencpp ${s}.srv")
    list(APPEND headers "${inc}/${s}.h" "${inc}/${s}Request.h" "${inc}/${s}Response.h")
  endforeach()
  add_custom_target(${ARG_TARGET}_headers DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_headers)
  target_include_directories(${ARG_TARGET} SYSTEM INTERFACE "${gen}/include")
endfunction()

# Debian 12's ROS 1 headers predate C++20: its message headers (generated in 2020) and
# ros/serialization.h name `Allocator::rebind`, which C++20 removed. vtr is C++20, so the
# headers of the message packages it includes are generated again here with Debian's own
# gencpp 0.7 (which writes std::allocator_traits; same definitions, same MD5 sums, same
# layout), and ros/serialization.h's three rebinds are rewritten the same way at configure
# time. Both go first on the ROS edge's include path (${VTR_ROS_GEN}/include).
function(vtr_ros_cxx20_headers)
  cmake_parse_arguments(ARG "" "TARGET" "PACKAGES" ${ARGN})
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/gen")
  file(READ /usr/include/ros/serialization.h text)
  string(REPLACE "typename ContainerAllocator::template rebind<T>::other"
                 "typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<T>"
                 text "${text}")
  # Its quoted includes were relative to /usr/include/ros.
  string(REPLACE "#include \"roscpp_serialization_macros.h\"" "#include <ros/roscpp_serialization_macros.h>" text "${text}")
  string(REPLACE "#include \"serialized_message.h\"" "#include <ros/serialized_message.h>" text "${text}")
  file(WRITE "${gen}/include/ros/serialization.h" "${text}")
  set(includes "")
  foreach(pkg IN LISTS ARG_PACKAGES)
    list(APPEND includes -I${pkg}:/usr/share/${pkg}/msg)
  endforeach()
  set(headers "")
  foreach(pkg IN LISTS ARG_PACKAGES)
    file(GLOB defs /usr/share/${pkg}/msg/*.msg /usr/share/${pkg}/srv/*.srv)
    foreach(def IN LISTS defs)
      get_filename_component(name "${def}" NAME_WE)
      set(out "${gen}/include/${pkg}/${name}.h")
      add_custom_command(
        OUTPUT "${out}"
        COMMAND ${VTR_ROS_PYTHON} /usr/lib/gencpp/gen_cpp.py ${def} -p ${pkg}
                -o ${gen}/include/${pkg} -e /usr/share/gencpp ${includes}
        DEPENDS ${def}
        COMMENT "gencpp ${pkg}/${name} (C++20)")
      list(APPEND headers "${out}")
    endforeach()
  endforeach()
  add_custom_target(${ARG_TARGET}_headers DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_headers)
  target_include_directories(${ARG_TARGET} SYSTEM BEFORE INTERFACE "${gen}/include")
endfunction()
