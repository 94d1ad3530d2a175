# formbench::qp: the QP formulation and the exact dense solver (Eigen only).
formbench_library(qp SOURCES src/dense_qp.cpp src/goldfarb_idnani.cpp DEPENDS Eigen3::Eigen)

# formbench::ipopt: the Ipopt adapter; Ipopt is linked PRIVATE so its types never leak.
formbench_library(ipopt SOURCES src/ipopt_qp.cpp DEPENDS formbench::qp PRIVATE_DEPENDS PkgConfig::IPOPT)
