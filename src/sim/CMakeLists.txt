# The Bullet world: bodies from our meshes (assimp), Robin as a btMultiBody with joint motors,
# grasps, the user's hand, contact queries and snapshots.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(assimp REQUIRED)
add_library(sim mesh_library.cpp sim_world.cpp robot_parts.cpp collision_query.cpp user_hand.cpp human_hand.cpp)
target_link_libraries(sim PUBLIC robot PkgConfig::BULLET PRIVATE assimp::assimp)
# Bullet's headers are not -Wconversion clean
get_target_property(_bullet_inc PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(sim SYSTEM PUBLIC ${_bullet_inc})
