# 3D view benchmark: the path geometry of the generated 1,000,000-line program. The builder is
# plain C++ over core (no Qt), so its source is compiled in directly and the benchmark needs
# no Qt3D.
hexamill_add_benchmark(bench_pathgeometry
    SOURCES bench_pathgeometry.cpp program_generator.cpp
            "${PROJECT_SOURCE_DIR}/ui/view3d/path_geometry.cpp"
            "${PROJECT_SOURCE_DIR}/ui/view3d/path_lod.cpp")
target_include_directories(bench_pathgeometry PRIVATE "${PROJECT_SOURCE_DIR}")
