add_library(task task_vocabulary.cpp table_assembly.cpp symbolic_world.cpp)
target_link_libraries(task PUBLIC pil)
