# protean_controllers: everything that decides. Pure code on Eigen: no Bullet here.
add_library(protean_controllers INTERFACE)
target_include_directories(protean_controllers INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(protean_controllers INTERFACE Eigen3::Eigen)
