# OMPL planning in an arm's joint space (Debian's OMPL 1.5 gives variables, no target).
find_package(ompl REQUIRED)
# OMPL_LIBRARIES may name boost libraries that are not installed: keep only what exists
set(_ompl_libs "")
foreach(lib ${OMPL_LIBRARIES})
  if(EXISTS "${lib}" OR NOT IS_ABSOLUTE "${lib}")
    list(APPEND _ompl_libs "${lib}")
  endif()
endforeach()
add_library(plan arm_planner.cpp trajectory.cpp)
target_include_directories(plan PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(plan PUBLIC robot PRIVATE ${_ompl_libs})
