find_package(GTest REQUIRED)
include(GoogleTest)

# one test program per layer (architecture.md: each layer has its own test folder)
function(pilsim_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pilsim_app GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PILSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

pilsim_unit_test(test_pil
  pil/association_table_test.cpp pil/anticipation_test.cpp pil/table1_replay_test.cpp
  pil/correction_test.cpp pil/policies_test.cpp)
pilsim_unit_test(test_task task/table_assembly_test.cpp)
pilsim_unit_test(test_robot robot/kinematics_test.cpp robot/dynamics_test.cpp)
target_link_libraries(test_robot PRIVATE robot)
target_compile_definitions(test_robot PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pilsim_unit_test(test_sim sim/sim_world_test.cpp)
target_link_libraries(test_sim PRIVATE sim physical)
target_compile_definitions(test_sim PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the user's hand: sim only (not pilsim_app), so it builds without the layers above
add_executable(test_hand sim/human_hand_test.cpp)
target_link_libraries(test_hand PRIVATE sim perception GTest::gtest GTest::gtest_main)
target_compile_definitions(test_hand PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_hand PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
pilsim_unit_test(test_user user/virtual_user_test.cpp user/noisy_oracle_test.cpp)
pilsim_unit_test(test_loop loop/episode_test.cpp)
pilsim_unit_test(test_app app/scenario_test.cpp app/knowledge_json_test.cpp app/sweep_test.cpp
  app/study_test.cpp app/json_input_test.cpp app/learning_test.cpp app/stats_test.cpp
  app/eval_tally_test.cpp)

# the program as a user runs it
set(CLI_TEST ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh)
foreach(case run_writes_outputs run_same_seed_same_trace timeline_joins run_bad_scenario_exit2
        run_unknown_field_exit2 urdf_matches_generator run_camera_perception_fails_clearly sweep_jobs_independent
        sweep_paper_findings learnt_reuse check_reports_miss)
  add_test(NAME cli.${case} COMMAND bash ${CLI_TEST} ${case} $<TARGET_FILE:pilsim>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# bad input never crashes, never half-runs (issue 13): the broken-scenario corpus of
# tests/data/bad_scenarios/, generated and special files, strict command lines, --out, signals,
# and the inputs of tests/data/fuzz_regressions/ (tools/fuzz.sh)
foreach(case corpus generated command_line check_every_file out_checked_first interrupted
        fuzz_regressions datasets)
  add_test(NAME bad_input.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_input_test.sh
           ${case} $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bad_input.${case} PROPERTIES LABELS cli TIMEOUT 600)
endforeach()

# the physical world in Bullet (Release only: each test simulates tens of seconds)
add_executable(test_physical physical/physical_world_test.cpp physical/outcome_test.cpp)
target_link_libraries(test_physical PRIVATE pilsim_app physical GTest::gtest GTest::gtest_main)
target_compile_definitions(test_physical PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_physical PROPERTIES LABELS physical TIMEOUT 600 DISCOVERY_TIMEOUT 60)

add_executable(test_plan plan/arm_planner_test.cpp)
target_link_libraries(test_plan PRIVATE pilsim_app physical plan GTest::gtest GTest::gtest_main)
target_compile_definitions(test_plan PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_plan PROPERTIES LABELS physical TIMEOUT 300 DISCOVERY_TIMEOUT 60)

add_test(NAME cli.render_writes_pngs COMMAND bash ${CLI_TEST} render_writes_pngs
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.render_writes_pngs PROPERTIES LABELS render)
add_test(NAME physical.camera_closed_loop_one_table COMMAND bash ${CLI_TEST}
         camera_closed_loop_one_table $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(physical.camera_closed_loop_one_table PROPERTIES LABELS physical TIMEOUT 600)
add_test(NAME physical.camera_high_noise_one_table COMMAND bash ${CLI_TEST}
         camera_high_noise_one_table $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(physical.camera_high_noise_one_table PROPERTIES LABELS "physical;camera" TIMEOUT 600)
add_test(NAME physical.dump_images_one_table COMMAND bash ${CLI_TEST} dump_images_one_table
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(physical.dump_images_one_table PROPERTIES LABELS physical TIMEOUT 600)

add_test(NAME cli.sweep_shards_merge COMMAND bash ${CLI_TEST} sweep_shards_merge
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.sweep_shards_merge PROPERTIES LABELS cli TIMEOUT 600)

# the physical world end to end
add_test(NAME physical.decides COMMAND bash ${CLI_TEST} physical_decides
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(physical.decides PROPERTIES LABELS physical TIMEOUT 600)

# every scenario under assets/scenes/ is checked (pilsim check)
file(GLOB SCENES ${PROJECT_SOURCE_DIR}/assets/scenes/*.json)
foreach(scene ${SCENES})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME check.${stem} COMMAND pilsim check ${scene} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(check.${stem} PROPERTIES LABELS cli)
endforeach()

# the renderer, headless (EGL device or Mesa surfaceless): DISPLAY is unset on purpose
add_executable(test_render render/render_test.cpp render/outcome_images_test.cpp
  render/targets_test.cpp)
target_link_libraries(test_render PRIVATE pilsim_app perception render physical GTest::gtest GTest::gtest_main)
target_compile_definitions(test_render PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PILSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_render PROPERTIES LABELS render TIMEOUT 300 DISCOVERY_TIMEOUT 60
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# the gesture detector and the gesture views, headless (DISPLAY unset); the held-out tests
# render a few hundred frames
add_executable(test_vision vision/vision_test.cpp vision/sensor_test.cpp
  vision/camera_perception_test.cpp vision/pixel_steps_test.cpp vision/occluder_test.cpp
  vision/hand_parts_test.cpp vision/pointing_ray_test.cpp vision/wrist_cut_test.cpp
  vision/components_test.cpp vision/forest_test.cpp)
target_link_libraries(test_vision PRIVATE pilsim_app perception vision GTest::gtest GTest::gtest_main)
target_compile_definitions(test_vision PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_vision PROPERTIES LABELS vision TIMEOUT 300 DISCOVERY_TIMEOUT 60
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# pilsim view and pilsim demo (issue 7): a GLFW window under Xvfb (xvfb-run, installed by
# tools/setup.sh); the demo renders headless
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_executable(test_view view/view_test.cpp)
  target_link_libraries(test_view PRIVATE pilsim_app GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_view PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME view.viewer_and_demo
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_view>)
  set_tests_properties(view.viewer_and_demo PROPERTIES LABELS view TIMEOUT 300)
  add_test(NAME view.cli COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
           bash ${CMAKE_CURRENT_SOURCE_DIR}/view/view_cli_test.sh $<TARGET_FILE:pilsim>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(view.cli PROPERTIES LABELS view TIMEOUT 300)
endif()

# the soak (issue 13): 1000 symbolic and 6 physical episodes in one process, resident memory
# flat (label soak; PILSIM_SOAK_SYMBOLIC and PILSIM_SOAK_PHYSICAL set the counts)
add_executable(test_soak app/soak_test.cpp)
target_link_libraries(test_soak PRIVATE pilsim_app GTest::gtest GTest::gtest_main)
target_compile_definitions(test_soak PRIVATE PILSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_soak PROPERTIES LABELS soak TIMEOUT 900 DISCOVERY_TIMEOUT 60)

# a sharded sweep on a one-node Slurm on this machine (GNU parallel when a daemon cannot start)
add_test(NAME cluster.slurm_sharded_sweep COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cluster/slurm_test.sh
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm_sharded_sweep PROPERTIES LABELS cluster TIMEOUT 600 RUN_SERIAL TRUE)

# the docs' examples (issue 19): every command and scenario example of README.md and docs/
# is run and what the docs quote is compared with what the program prints
# (tools/doc_test.py; PILSIM_UPDATE_DOCS=1 rewrites stale quoted outputs)
set(PILSIM_DOC_PAGES README.md docs/tutorial.md docs/cli.md docs/scenario.md docs/metrics.md
    docs/protocol.md docs/physical.md docs/vision.md docs/viewer.md docs/rendering.md
    docs/architecture.md docs/hand.md docs/meshes.md)
add_test(NAME docs.examples COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/doc_test.py
         --pilsim $<TARGET_FILE:pilsim> ${PILSIM_DOC_PAGES} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.examples PROPERTIES LABELS docs TIMEOUT 900)
add_test(NAME docs.doc_test_itself COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/doc_test_self.sh
         $<TARGET_FILE:pilsim> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.doc_test_itself PROPERTIES LABELS docs)
