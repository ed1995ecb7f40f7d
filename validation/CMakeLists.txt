add_executable(paper_validation paper_validation.cpp)
target_link_libraries(paper_validation PRIVATE flexbeam::flexbeam)
find_package(Threads REQUIRED)
target_link_libraries(paper_validation PRIVATE Threads::Threads)
