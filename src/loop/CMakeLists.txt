add_library(loop episode.cpp timeline.cpp trace.cpp)
target_link_libraries(loop PUBLIC user task pil)
