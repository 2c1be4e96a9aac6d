find_package(GTest REQUIRED)
include(GoogleTest)

# bench_test(NAME LIB...): a test executable that links the libraries its includes name (and
# what they link), nothing else: a change in one folder relinks only the tests that use it.
function(bench_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE BENCH_EXE="$<TARGET_FILE:bench>")
  add_dependencies(${name} bench)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

bench_test(test_eval_reference bench_core bench_io bench_util)
bench_test(test_core bench_core)
bench_test(test_allocator bench_util)
bench_test(test_evaluate_steps bench_core)
bench_test(test_partial bench_core)
bench_test(test_orientation bench_core)
bench_test(test_trajectory_io bench_io bench_util)
bench_test(test_image_file bench_io bench_util ${OpenCV_LIBS})
bench_test(test_loaders bench_core bench_datasets bench_io bench_pipelines bench_util)
bench_test(test_synthetic bench_datasets bench_io bench_util)
bench_test(test_kinect_depth bench_datasets bench_io bench_util)
bench_test(test_config bench_config bench_features bench_pipelines bench_runner_base bench_util)
bench_test(test_runner bench_core bench_datasets bench_io bench_report bench_util)
bench_test(test_surf bench_datasets bench_features bench_sfm bench_util)
bench_test(test_mapper bench_sfm)
bench_test(test_sfm bench_core bench_datasets bench_io bench_pipelines bench_sfm bench_util SQLite::SQLite3)
bench_test(test_rgbd bench_core bench_datasets bench_io bench_pipelines bench_rgbd bench_util)
bench_test(test_c2m bench_c2m bench_io bench_util)
bench_test(test_compare bench_report bench_util)
bench_test(test_results_db bench_db bench_io bench_util)
bench_test(test_history bench_history bench_report bench_db bench_data bench_io bench_util)
bench_test(test_bisect bench_data bench_io bench_util)
bench_test(test_determinism bench_util)
bench_test(test_scratch bench_util)
bench_test(test_open3d bench_util)
bench_test(test_fair_comparison bench_datasets bench_report bench_util)
bench_test(test_report bench_report)
bench_test(test_html_report bench_datasets bench_report bench_util)
bench_test(test_tin2poly bench_io bench_model bench_util)
bench_test(test_georef bench_config bench_geo bench_util)
bench_test(test_slurm bench_config bench_core bench_datasets bench_io bench_runner bench_util)
bench_test(test_tracker bench_datasets bench_tracker bench_util)
bench_test(test_faults bench_core bench_datasets bench_io bench_util)
bench_test(test_integrity bench_datasets bench_io bench_util)
bench_test(test_commands bench_io bench_util ${OpenCV_LIBS})
bench_test(test_fetch bench_data bench_datasets bench_util)
bench_test(test_nvm bench_io bench_util)
bench_test(test_vsfm bench_datasets bench_io bench_util)
bench_test(test_sweep bench_config bench_datasets bench_util)
bench_test(test_perturb bench_config bench_datasets bench_report bench_util)

# The SLURM executor on a real single-node cluster started by the test (skipped without
# slurmctld/slurmd/munge or root; scripts/install-deps.sh installs them).
add_test(NAME slurm_cluster COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/test_slurm_cluster.sh $<TARGET_FILE:bench>)
# COST: started first, so its minute of waiting for the time limit overlaps the other tests.
set_tests_properties(slurm_cluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 COST 10000)

# Every shipped config (configs/*.yaml) loads, checks and plans its runs (bench run --dry-run).
add_test(NAME shipped_configs COMMAND ${CMAKE_SOURCE_DIR}/tests/test_configs.sh $<TARGET_FILE:bench>)

# bench eval against an independent evaluator (tests/reference/evaluator.py, numpy) on generated
# trajectory pairs: the reference check that runs on every clone (#45).
add_test(NAME reference_figures COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/reference/check_eval.py $<TARGET_FILE:bench>)

# tests/mutations.txt names files, lines and tests that exist (scripts/mutate.py --check).
add_test(NAME mutation_list COMMAND ${CMAKE_SOURCE_DIR}/tests/test_mutation_list.sh)

# The revision a build records is its tree's at build time (cmake/git_revision.cmake).
add_test(NAME build_revision COMMAND ${CMAKE_SOURCE_DIR}/tests/test_revision.sh $<TARGET_FILE:bench>)

# Folders are libraries and every include follows the links (scripts/check-layers.py), the
# architecture picture is the one CMakeLists.txt draws and bench is light (scripts/architecture.py);
# both checks refuse a planted violation on a scratch copy.
add_test(NAME layers COMMAND ${CMAKE_SOURCE_DIR}/tests/test_layers.sh)
bench_test(test_patch_refine bench_core bench_features bench_pipelines bench_util)

# The Python package slam_bench (python/): its evaluator equals bench eval, its loaders read a
# real bench run's database and folders (python3 -m pytest, Debian's python3-pytest).
add_test(NAME python_package COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests)
set_tests_properties(python_package PROPERTIES ENVIRONMENT "BENCH_EXE=$<TARGET_FILE:bench>;BENCH_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
