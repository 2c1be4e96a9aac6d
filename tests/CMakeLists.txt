find_package(GTest REQUIRED)
include(GoogleTest)

function(bench_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE bench_harness GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE BENCH_EXE="$<TARGET_FILE:bench>")
  add_dependencies(${name} bench)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

bench_test(test_eval_reference)
bench_test(test_core)
bench_test(test_trajectory_io)
bench_test(test_loaders)
bench_test(test_synthetic)
bench_test(test_config)
bench_test(test_runner)
bench_test(test_surf)
bench_test(test_sfm)
bench_test(test_rgbd)
bench_test(test_c2m)
bench_test(test_compare)
bench_test(test_report)
bench_test(test_tin2poly)
bench_test(test_georef)
bench_test(test_slurm)

# The SLURM executor on a real single-node cluster started by the test (skipped without
# slurmctld/slurmd/munge or root; scripts/install-deps.sh installs them).
add_test(NAME slurm_cluster COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/test_slurm_cluster.sh $<TARGET_FILE:bench>)
# COST: started first, so its minute of waiting for the time limit overlaps the other tests.
set_tests_properties(slurm_cluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 10000)
