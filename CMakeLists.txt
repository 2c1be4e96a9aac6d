cmake_minimum_required(VERSION 3.20)
# C is enabled as well: PCL's VTK config needs MPI's C target on Debian 12.
project(slam_bench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Linking is most of an incremental build (about 30 executables after a change in src/core, on 2
# cores): lld links test_sfm in 0.4 s where ld.bfd takes 2.7 s (gold 0.6 s). The fastest linker
# the compiler accepts is used.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld BENCH_HAVE_LLD)
check_linker_flag(CXX -fuse-ld=gold BENCH_HAVE_GOLD)
if(BENCH_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
elseif(BENCH_HAVE_GOLD)
  add_link_options(-fuse-ld=gold)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d flann)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(CURL REQUIRED)
find_package(LibArchive REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Ceres REQUIRED)
find_package(PCL 1.10 REQUIRED COMPONENTS common filters)
find_package(GeographicLib REQUIRED)
# ViSP: only the modules the model tracker uses.
find_package(VISP REQUIRED COMPONENTS visp_core visp_mbt)

# Harness revision, recorded in every run folder: generated/build_revision.h, written at every
# build by cmake/git_revision.cmake when the revision changed (a commit, an edit: "-dirty"), so a
# binary never claims the revision of an earlier configure. Only its few includers recompile.
configure_file(src/util/build_info.h.in ${CMAKE_BINARY_DIR}/generated/build_info.h @ONLY)
add_custom_target(bench_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/build_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_revision.h
  COMMENT "" VERBATIM)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Folders are libraries: each folder under src/ (and datasets/, pipelines/) is one library that
# links what its includes show, nothing more (docs/architecture.md draws the layers). Every
# target sees the tree from its root ("src/core/...") and the generated build_info.h.
include_directories(${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)

# --- util: errors, text, parameters, option tables, processes (no numerics, no formats) -------
add_library(bench_util STATIC
  src/util/error.cc
  src/util/text.cc
  src/util/params.cc
  src/util/option_table.cc
  src/util/grid.cc
  src/util/subprocess.cc
  src/util/allocator.cc
)
target_link_libraries(bench_util PUBLIC nlohmann_json::nlohmann_json Threads::Threads)

# --- core: numerics only (trajectory, sync, geometry, metrics); no I/O ------------------------
include(${CMAKE_SOURCE_DIR}/cmake/core_sources.cmake)
add_library(bench_core STATIC ${BENCH_CORE_SOURCES})
target_link_libraries(bench_core PUBLIC Eigen3::Eigen bench_util)  # util: OptionError, the key of a refused option

# --- features: in-house SURF and matching (numerics on images; no I/O) ----------------------
# Its light base: the options a config may set (no OpenCV), for config checks and planning.
add_library(bench_feature_options STATIC src/features/feature_options.cc)
target_link_libraries(bench_feature_options PUBLIC bench_util)
add_library(bench_features STATIC
  src/features/surf.cc
  src/features/matching.cc
  src/features/guided_matching.cc
  src/features/opencv_sift.cc
  src/features/patch_refine.cc
)
target_link_libraries(bench_features PUBLIC bench_feature_options bench_util ${OpenCV_LIBS} Eigen3::Eigen)

# --- sfm: two-view geometry, bundle adjustment, incremental reconstruction (numerics) --------
# Its light base: the mapper's options (no OpenCV, no Ceres).
add_library(bench_sfm_options STATIC src/sfm/incremental_options.cc)
target_link_libraries(bench_sfm_options PUBLIC bench_util)
add_library(bench_sfm STATIC
  src/sfm/two_view.cc
  src/sfm/bundle_adjustment.cc
  src/sfm/tracks.cc
  src/sfm/initial_pair.cc
  src/sfm/next_image.cc
  src/sfm/triangulation.cc
  src/sfm/mapper.cc
)
target_link_libraries(bench_sfm PUBLIC bench_sfm_options bench_core bench_util ${OpenCV_LIBS} Ceres::ceres)

# --- rgbd: frames with depth, motion from depth, pose graph, RGB-D odometry (numerics) --------
# Its light base: the odometry's options (no OpenCV, no Ceres).
add_library(bench_rgbd_options STATIC src/rgbd/rgbd_options.cc)
target_link_libraries(bench_rgbd_options PUBLIC bench_feature_options bench_core bench_util)
add_library(bench_rgbd STATIC
  src/rgbd/rgbd_frame.cc
  src/rgbd/motion.cc
  src/rgbd/depth_alignment.cc
  src/rgbd/pose_graph.cc
  src/rgbd/rgbd_odometry.cc
  src/rgbd/keyframe_ba.cc
  src/rgbd/depth_registration.cc
  src/rgbd/depth_offset_estimate.cc
)
target_link_libraries(bench_rgbd PUBLIC bench_rgbd_options bench_core bench_features bench_sfm ${OpenCV_LIBS} Ceres::ceres)

# --- c2m: cloud-to-mesh distances (AABB tree, exact point-triangle distance; numerics) --------
add_library(bench_c2m STATIC
  src/c2m/point_triangle.cc
  src/c2m/aabb_tree.cc
  src/c2m/pseudo_normals.cc
  src/c2m/c2m.cc
)
target_link_libraries(bench_c2m PUBLIC bench_core bench_util)

# --- geo: georeferencing exports (GeographicLib in this library only) -------------------------
add_library(bench_geo STATIC src/geo/georef.cc)
target_include_directories(bench_geo PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(bench_geo PUBLIC bench_core PRIVATE ${GeographicLib_LIBRARIES})

# --- io: files (trajectories, clouds, meshes, models, json, yaml, atomic writes, locks) -------
add_library(bench_io STATIC
  src/io/atomic_file.cc
  src/io/trajectory_io.cc
  src/io/ply.cc
  src/io/metrics_json.cc
  src/io/eval_options.cc
  src/io/evaluate_files.cc
  src/io/colmap_model.cc
  src/io/nvm.cc
  src/io/mesh_io.cc
  src/io/c2m_output.cc
  src/io/json_file.cc
  src/io/yaml_reader.cc
  src/io/folder_lock.cc
  src/io/output_path.cc
  src/io/image_file.cc
)
target_link_libraries(bench_io PUBLIC bench_core bench_util bench_c2m nlohmann_json::nlohmann_json yaml-cpp PRIVATE ZLIB::ZLIB)

# --- model: CAD models for the tracker from survey data (tin2poly) ----------------------------
add_library(bench_model STATIC src/model/tin2poly.cc)
target_link_libraries(bench_model PUBLIC bench_io bench_util)

# --- datasets: loaders of the public layouts and the synthetic generator ----------------------
# Its light base: what a config says of a dataset (its spec, the perturbation axes, the synthetic
# scenes' options), for the commands that read results and must not load OpenCV's imgcodecs
# (140 shared libraries through GDAL).
add_library(bench_dataset_spec STATIC
  datasets/dataset_spec.cc
  datasets/perturbation.cc
  datasets/synthetic/synthetic_options.cc
)
target_link_libraries(bench_dataset_spec PUBLIC bench_util nlohmann_json::nlohmann_json)
# The loaders: what a dataset's files say (frames, stamps, intrinsics, ground truth, image sizes
# from their headers), light as well, so that planning a matrix reads the datasets without OpenCV.
add_library(bench_dataset_loaders STATIC
  datasets/dataset.cc
  datasets/loaders/tum.cc
  datasets/loaders/strecha.cc
  datasets/loaders/seven_scenes.cc
  datasets/loaders/eth3d.cc
  datasets/loaders/euroc.cc
  datasets/loaders/kitti.cc
  datasets/loaders/icl_nuim.cc
  datasets/loaders/castle.cc
  datasets/loaders/visp_mbt.cc
  datasets/loaders/registry.cc
  datasets/loaders/loader_util.cc
  datasets/loaders/number_files.cc
)
target_link_libraries(bench_dataset_loaders PUBLIC bench_dataset_spec bench_io bench_core bench_util)
# The pixels: images and depth as the dataset says, perturbed; the synthetic generator.
add_library(bench_datasets STATIC
  datasets/images.cc
  datasets/perturb_images.cc
  datasets/synthetic/quad_scene.cc
  datasets/synthetic/corridor_scene.cc
  datasets/synthetic/courtyard_scene.cc
  datasets/synthetic/ring_scene.cc
  datasets/synthetic/room_scene.cc
  datasets/synthetic/kinect_depth.cc
  datasets/synthetic/renderer.cc
  datasets/synthetic/generator.cc
)
target_link_libraries(bench_datasets PUBLIC bench_dataset_loaders bench_dataset_spec bench_io bench_util bench_core ${OpenCV_LIBS})

# --- tracker: ViSP model-based tracking (ViSP headers in visp_model_tracker.cc only) ----------
# Its light base: the tracker's options and ViSP's version (no ViSP, no OpenCV).
add_library(bench_tracker_options STATIC src/tracker/tracker_options.cc)
target_link_libraries(bench_tracker_options PUBLIC bench_core bench_util)
target_compile_definitions(bench_tracker_options PRIVATE BENCH_VISP_VERSION="${VISP_VERSION_MAJOR}.${VISP_VERSION_MINOR}.${VISP_VERSION_PATCH}")
add_library(bench_tracker STATIC
  src/tracker/visp_model_tracker.cc
  src/tracker/model_aided.cc
  src/tracker/initial_pose.cc
)
target_link_libraries(bench_tracker PUBLIC bench_tracker_options bench_core bench_rgbd bench_sfm bench_util ${OpenCV_LIBS})
target_include_directories(bench_tracker PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(bench_tracker PRIVATE ${VISP_LIBRARIES})

# --- pipelines: one folder per pipeline behind one interface ----------------------------------
# Its light base: every type's options, checks, requirements and tool versions
# (pipelines/<type>/<type>_options.cc), for config checks, planning and `bench params`.
add_library(bench_pipeline_options STATIC
  pipelines/pipeline_types.cc
  pipelines/colmap/colmap_options.cc
  pipelines/external/external_options.cc
  pipelines/vsfm/vsfm_options.cc
  pipelines/sfm/sfm_options.cc
  pipelines/rgbd/rgbd_options.cc
  pipelines/open3d/open3d_options.cc
  pipelines/tracker/tracker_options.cc
)
target_link_libraries(bench_pipeline_options PUBLIC bench_dataset_loaders bench_feature_options bench_sfm_options bench_rgbd_options bench_tracker_options bench_util)
# The pipelines themselves, run in a cell's process (bench-full _cell).
add_library(bench_pipelines STATIC
  pipelines/pipeline.cc
  pipelines/registry.cc
  pipelines/colmap/colmap_pipeline.cc
  pipelines/colmap/colmap_database.cc
  pipelines/external/external_pipeline.cc
  pipelines/vsfm/vsfm_pipeline.cc
  pipelines/sfm/keypoint_refinement.cc
  pipelines/sfm/sfm_pipeline.cc
  pipelines/rgbd/rgbd_pipeline.cc
  pipelines/rgbd/map_fusion.cc
  pipelines/open3d/open3d_pipeline.cc
  pipelines/tracker/tracker_pipeline.cc
)
target_link_libraries(bench_pipelines PUBLIC bench_pipeline_options bench_datasets bench_features bench_io bench_rgbd bench_sfm bench_tracker bench_util)
# PCL only where the map is fused (one translation unit).
target_include_directories(bench_pipelines PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_pipelines PRIVATE ${PCL_LIBRARIES} SQLite::SQLite3)

# --- data: the dataset catalogue, downloads, archives, checksums (libcurl, libarchive here) -----
# Its light base: the catalogue and where its datasets live (config checks and planning read them).
add_library(bench_catalog STATIC src/data/catalog.cc src/data/data_paths.cc)
target_link_libraries(bench_catalog PUBLIC bench_dataset_spec bench_io bench_util)
add_library(bench_data STATIC
  src/data/download.cc
  src/data/archive.cc
  src/data/sha256.cc
  src/data/fetch.cc
)
target_link_libraries(bench_data PUBLIC bench_catalog bench_datasets bench_io bench_util PRIVATE CURL::libcurl LibArchive::LibArchive OpenSSL::Crypto)
# The catalogue the data commands and `source:` read unless BENCH_CATALOG names another.
set_source_files_properties(src/data/catalog.cc PROPERTIES COMPILE_DEFINITIONS BENCH_DEFAULT_CATALOG="${CMAKE_SOURCE_DIR}/datasets/catalog.yaml")

# --- config: what a config declares (datasets, pipelines, evaluation, executor, sweeps) -------
add_library(bench_config STATIC
  src/config/config.cc
  src/config/dataset_options.cc
  src/config/sweep.cc
  src/config/config_load.cc
  src/config/slurm_options.cc
  src/config/config_sources.cc
)
target_link_libraries(bench_config PUBLIC bench_core bench_catalog bench_dataset_spec bench_geo bench_io bench_pipeline_options bench_util yaml-cpp)

# --- runner: the matrix of isolated runs, local or on SLURM ------------------------------------
# Light: planning, the executors and each run's parent side (it runs `bench-full _cell`, reads what
# the cell wrote, evaluates, measures the cloud), so that `bench run --dry-run` needs no pipeline.
add_library(bench_runner_base STATIC
  src/runner/cell_spec.cc
  src/runner/process.cc
  src/runner/supervise.cc
  src/runner/identity.cc
  src/runner/plan.cc
  src/runner/estimate.cc
  src/runner/requirements.cc
  src/runner/dry_run.cc
  src/runner/executor.cc
  src/runner/local_executor.cc
  src/runner/slurm_script.cc
  src/runner/slurm_accounting.cc
  src/runner/slurm_executor.cc
  src/runner/run_cell.cc
  src/runner/versions.cc
)
add_dependencies(bench_runner_base bench_revision)
# OpenCV's version header only (versions.cc names the OpenCV the harness was built with).
target_include_directories(bench_runner_base PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_runner_base PUBLIC bench_c2m bench_config bench_dataset_loaders bench_geo bench_io bench_pipeline_options bench_results bench_util)
# The matrix run (it makes the synthetic datasets) and the cell's process (it runs the pipeline).
add_library(bench_runner STATIC
  src/runner/run_matrix.cc
  src/runner/cell_main.cc
)
target_link_libraries(bench_runner PUBLIC bench_runner_base bench_datasets bench_pipelines bench_util ${OpenCV_LIBS})

# --- results: a results folder as written (run folders, run states, the figures' table) --------
add_library(bench_results STATIC src/results/run_folder.cc src/results/metric_defs.cc)
target_link_libraries(bench_results PUBLIC bench_io bench_util)

# --- db: the results database (SQLite here only): runs and figures over sessions ---------------
add_library(bench_db STATIC src/db/sqlite.cc src/db/schema.cc src/db/results_db.cc src/db/queries.cc src/db/reuse.cc)
target_link_libraries(bench_db PUBLIC bench_results bench_io bench_util PRIVATE SQLite::SQLite3)

# --- history: a cell over its sessions (steps, what changed), the gate's noise, history.html -----
add_library(bench_history STATIC src/history/identity_diff.cc src/history/history_model.cc src/history/history_views.cc src/history/noise_gate.cc)
target_link_libraries(bench_history PUBLIC bench_core bench_db bench_html bench_results bench_util)

# --- bisect: the first commit at which a cell got worse beyond its noise (git worktrees) ---------
add_library(bench_bisect STATIC src/bisect/bisect.cc)
target_link_libraries(bench_bisect PUBLIC bench_history bench_io bench_results bench_core bench_util)

# --- html: what every HTML page shares (stylesheet, script, inline SVG plots) -----------------
add_library(bench_html STATIC src/html/page_assets.cc src/html/svg_plot.cc)
target_link_libraries(bench_html PUBLIC bench_util)

# --- report: tables, statistics, comparisons, the HTML report (reads run folders) ------------
add_library(bench_report STATIC
  src/report/summary.cc
  src/report/compare.cc
  src/report/report.cc
  src/report/report_model.cc
  src/report/report_markdown.cc
  src/report/report_csv.cc
  src/report/report_latex.cc
  src/report/report_json.cc
  src/report/report_html.cc
  src/report/run_details.cc
  src/report/terminal_summary.cc
  src/report/statistics.cc
)
target_link_libraries(bench_report PUBLIC bench_dataset_spec bench_html bench_io bench_results bench_util)

# --- the CLI: thin ----------------------------------------------------------------------------
# Two executables. bench-full has every command and links the pipelines' libraries (OpenCV,
# Ceres, PCL, ViSP: ~300 shared libraries, 0.3 s and 100 MB before main). bench, the one users
# call, runs the light commands (eval, c2m, model) with the harness's own libraries and hands every
# other command to bench-full beside it (src/cli/main_lean.cc).
# docs/cli.md is every command's --help (src/cli/help.cc): embedded at configure time, and a
# change to it configures again.
file(READ ${CMAKE_SOURCE_DIR}/docs/cli.md BENCH_CLI_MD)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/cli.md)
configure_file(src/cli/cli_md.cc.in ${CMAKE_BINARY_DIR}/generated/cli_md.cc @ONLY)
add_library(bench_cli_common STATIC src/cli/run_command.cc src/cli/eval_flags.cc src/cli/help.cc ${CMAKE_BINARY_DIR}/generated/cli_md.cc)
target_link_libraries(bench_cli_common PUBLIC bench_io)
add_executable(bench-full
  src/cli/main.cc
  src/cli/cmd_run.cc
  src/cli/run_request.cc
  src/cli/cmd_eval.cc
  src/cli/cmd_eval_run.cc
  src/cli/cmd_synth.cc
  src/cli/cmd_params.cc
  src/cli/cmd_summary.cc
  src/cli/cmd_features.cc
  src/cli/cmd_c2m.cc
  src/cli/cmd_compare.cc
  src/cli/cmd_report.cc
  src/cli/cmd_model.cc
  src/cli/cmd_data.cc
  src/cli/cmd_db.cc
  src/cli/cmd_history.cc
  src/cli/cmd_bisect.cc
)
add_dependencies(bench-full bench_revision bench-open3d)
target_link_libraries(bench-full PRIVATE bench_cli_common bench_bisect bench_db bench_history bench_report bench_runner bench_config bench_data bench_model bench_pipelines)
add_executable(bench
  src/cli/main_lean.cc
  src/cli/run_request.cc
  src/cli/cmd_params.cc
  src/cli/cmd_eval.cc
  src/cli/cmd_c2m.cc
  src/cli/cmd_model.cc
  src/cli/cmd_db.cc
  src/cli/cmd_history.cc
  src/cli/cmd_bisect.cc
  src/cli/cmd_summary.cc
  src/cli/cmd_report.cc
  src/cli/cmd_compare.cc
)
target_link_libraries(bench PRIVATE bench_cli_common bench_bisect bench_db bench_history bench_report bench_runner_base bench_io bench_model bench_c2m bench_core)
add_dependencies(bench bench-full)

# --- bench-open3d: Open3D's RGB-D odometry and TSDF fusion in an executable of its own --------
# (the open3d pipeline runs it; Open3D and its GL libraries are loaded by it alone).
find_package(Open3D REQUIRED HINTS /usr/lib/x86_64-linux-gnu/cmake/Open3D)
add_executable(bench-open3d pipelines/open3d/open3d_tool.cc)
target_link_libraries(bench-open3d PRIVATE Open3D::Open3D nlohmann_json::nlohmann_json)

# --- python: the slam_bench package (pure Python) with its compiled part _bench (pybind11) -------
# build/python/slam_bench is the package: its .py files copied from python/slam_bench and the
# module built beside them (PYTHONPATH=build/python; docs/python.md).
# Debian's interpreter (its python3-dev, pandas and pytest), never another one first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(pybind11_FOUND)
  # NO_EXTRAS: no LTO (GCC LTO objects do not link with lld, which the build prefers), no strip
  pybind11_add_module(_bench MODULE NO_EXTRAS python/bindings/bench_module.cc)
  target_link_libraries(_bench PRIVATE bench_io bench_results bench_util)
  set_target_properties(_bench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/slam_bench)
  file(GLOB BENCH_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/slam_bench/*.py)
  foreach(f ${BENCH_PY_SOURCES})
    get_filename_component(n ${f} NAME)
    configure_file(${f} ${CMAKE_BINARY_DIR}/python/slam_bench/${n} COPYONLY)
  endforeach()
else()
  message(FATAL_ERROR "pybind11 and Python 3 headers not found (Debian pybind11-dev, python3-dev: scripts/install-deps.sh); the Python module slam_bench._bench is part of the build")
endif()

# --- tests ----------------------------------------------------------------------------------
option(BENCH_BUILD_TESTS "Build the test suite" ON)
if(BENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
