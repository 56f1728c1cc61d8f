# The learning core: standard library only (architecture.md).
add_library(pil
  vocabulary.cpp association_table.cpp anticipation.cpp history.cpp
  policy.cpp pil_policy.cpp q_learning_policy.cpp)
target_include_directories(pil PUBLIC ${PROJECT_SOURCE_DIR}/src)
