# PhysicalWorld: PIL actions as motions, grasps, handovers and placements in the Bullet world.
add_library(physical physical_world.cpp motion.cpp hand.cpp handover.cpp placement.cpp
            user_steps.cpp
            user_clearance.cpp)
target_link_libraries(physical PUBLIC task sim robot plan)
# the default asset root of the user margin's meshes when run outside the source tree
target_compile_definitions(physical PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
