# PhysicalWorld: PIL actions as motions, grasps, handovers and placements in the Bullet world.
add_library(physical physical_world.cpp)
target_link_libraries(physical PUBLIC task sim robot plan)
