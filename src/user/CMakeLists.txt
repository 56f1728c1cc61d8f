add_library(user virtual_user.cpp noisy_oracle.cpp)
target_link_libraries(user PUBLIC task pil)
