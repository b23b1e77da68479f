# Google Benchmark of the algebra beside Eigen. Only this target uses -O3 -march=native; the library
# imposes no flags on its users.
add_executable(gafro_benchmark_algebra algebra_benchmark.cpp)
target_link_libraries(gafro_benchmark_algebra PRIVATE gafro::gafro benchmark::benchmark)
target_compile_options(gafro_benchmark_algebra PRIVATE -O3 -march=native -ffp-contract=fast)
