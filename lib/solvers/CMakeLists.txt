# formbench::qp: the QP formulation and the exact dense solver (Eigen only).
add_library(formbench_qp src/dense_qp.cpp src/goldfarb_idnani.cpp)
add_library(formbench::qp ALIAS formbench_qp)
target_include_directories(formbench_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_qp PUBLIC Eigen3::Eigen)

# formbench::ipopt: the Ipopt adapter; Ipopt is linked PRIVATE so its types never leak.
add_library(formbench_ipopt src/ipopt_qp.cpp)
add_library(formbench::ipopt ALIAS formbench_ipopt)
target_include_directories(formbench_ipopt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_ipopt PUBLIC formbench::qp PRIVATE PkgConfig::IPOPT)
