add_library(loop episode.cpp trace.cpp)
target_link_libraries(loop PUBLIC user task pil)
