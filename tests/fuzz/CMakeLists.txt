# Fuzz targets (clang's libFuzzer, under ASan + UBSan) for the parsers of untrusted files:
# trajectories (TUM, KITTI, EuRoC, COLMAP images.txt), meshes (PLY, OBJ, CAO, WRL; OBJ and the
# polygon triangulation on their own), downloaded archives (zip, tar, gz), the whole
# config (parseConfig: datasets, pipelines with their types' options, evaluation, executor), its YAML layer,
# config reader, the dataset catalogue, the dataset layouts' number files (intrinsics, 4x4 poses, cameras, XML) and image files (header sizes, 16-bit PNG depth). A project of its own, built by
# scripts/fuzz.sh with clang: only the I/O and numerics sources, no OpenCV/PCL/ViSP.
cmake_minimum_required(VERSION 3.20)
project(slam_bench_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(LibArchive REQUIRED)
find_package(ZLIB REQUIRED)

set(SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
include(${ROOT}/cmake/core_sources.cmake)
list(TRANSFORM BENCH_CORE_SOURCES PREPEND ${ROOT}/)
add_library(fuzz_parsers STATIC
  ${BENCH_CORE_SOURCES}
  ${ROOT}/src/util/error.cc
  ${ROOT}/src/util/text.cc
  ${ROOT}/src/io/atomic_file.cc
  ${ROOT}/src/io/trajectory_io.cc
  ${ROOT}/src/io/colmap_model.cc
  ${ROOT}/src/io/nvm.cc
  ${ROOT}/src/io/ply.cc
  ${ROOT}/src/io/mesh_io.cc
  ${ROOT}/src/io/yaml_reader.cc
  ${ROOT}/src/io/image_file.cc
  ${ROOT}/datasets/loaders/number_files.cc
  # the config: everything but the pipelines themselves (their params are read, not built)
  ${ROOT}/src/util/params.cc
  ${ROOT}/src/util/option_table.cc
  ${ROOT}/src/io/eval_options.cc
  ${ROOT}/src/util/grid.cc
  ${ROOT}/src/config/config.cc
  ${ROOT}/src/config/sweep.cc
  ${ROOT}/src/io/output_path.cc
  ${ROOT}/datasets/dataset_spec.cc
  ${ROOT}/datasets/perturbation.cc
  ${ROOT}/datasets/synthetic/synthetic_options.cc
  ${ROOT}/pipelines/pipeline_types.cc
  ${ROOT}/pipelines/colmap/colmap_options.cc
  ${ROOT}/pipelines/external/external_options.cc
  ${ROOT}/pipelines/vsfm/vsfm_options.cc
  ${ROOT}/pipelines/sfm/sfm_options.cc
  ${ROOT}/pipelines/rgbd/rgbd_options.cc
  ${ROOT}/pipelines/open3d/open3d_options.cc
  ${ROOT}/pipelines/tracker/tracker_options.cc
  ${ROOT}/src/features/feature_options.cc
  ${ROOT}/src/sfm/incremental_options.cc
  ${ROOT}/src/rgbd/rgbd_options.cc
  ${ROOT}/src/tracker/tracker_options.cc
  ${ROOT}/datasets/dataset.cc
  ${ROOT}/src/util/subprocess.cc
  ${ROOT}/src/config/slurm_options.cc
  ${ROOT}/src/config/dataset_options.cc
  ${ROOT}/src/geo/georef.cc
  # the dataset catalogue (`source:` in a config resolves through it)
  ${ROOT}/src/data/catalog.cc
  ${ROOT}/src/data/data_paths.cc
  # downloaded archives (zip, tar, gz: member names, sizes, CRCs)
  ${ROOT}/src/data/archive.cc
)
set_source_files_properties(${ROOT}/src/data/catalog.cc PROPERTIES COMPILE_DEFINITIONS BENCH_DEFAULT_CATALOG="${ROOT}/datasets/catalog.yaml")
set_source_files_properties(${ROOT}/src/tracker/tracker_options.cc PROPERTIES COMPILE_DEFINITIONS BENCH_VISP_VERSION="none-fuzz-build")
target_include_directories(fuzz_parsers PUBLIC ${ROOT})
target_compile_options(fuzz_parsers PUBLIC ${SAN} -fsanitize=fuzzer-no-link)
target_link_options(fuzz_parsers PUBLIC -fsanitize=address,undefined)
target_include_directories(fuzz_parsers PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(fuzz_parsers PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${GeographicLib_LIBRARIES} LibArchive::LibArchive ZLIB::ZLIB)

foreach(t fuzz_trajectory fuzz_mesh fuzz_obj fuzz_archive fuzz_yaml fuzz_dataset_files fuzz_image_file fuzz_config fuzz_catalog)
  add_executable(${t} ${t}.cc)
  target_link_libraries(${t} PRIVATE fuzz_parsers)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
