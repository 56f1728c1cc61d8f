# pilsim_mesh_gen: writes assets/meshes/*.glb (docs/meshes.md) and tests that the committed
# files are what it makes.
find_package(assimp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_executable(pilsim_mesh_gen
  main.cpp catalogue.cpp robot_meshes.cpp scene_meshes.cpp geometry.cpp gltf_io.cpp)
target_compile_features(pilsim_mesh_gen PRIVATE cxx_std_20)
target_link_libraries(pilsim_mesh_gen PRIVATE assimp::assimp Eigen3::Eigen)

# the committed meshes are byte for byte what the generator makes, and load back
add_test(NAME meshes.committed_match_generator
         COMMAND pilsim_mesh_gen --check ${PROJECT_SOURCE_DIR}/assets/meshes)
add_test(NAME meshes.load_back COMMAND pilsim_mesh_gen --verify ${PROJECT_SOURCE_DIR}/assets/meshes)
set_tests_properties(meshes.committed_match_generator meshes.load_back PROPERTIES LABELS cli)
