# Reference ranges of a pose in the grid: exact grid walk, marching, range image, strip table.
dsloc_library(dsloc_raycast
              SOURCES ray_caster.cc ray_cast_exact.cc ray_cast_marching.cc ray_cast_range_image.cc
                      ray_cast_range_image_build.cc ray_cast_strip_table.cc
                      internal/fan_rays.cc internal/fan_rays_avx2.cc
                      internal/fan_rays_avx512.cc internal/march.cc
                      internal/march_avx2.cc internal/march_avx512.cc
                      internal/walk_batch.cc internal/walk_avx512.cc
                      internal/range_image_common_avx512.cc
              PUBLIC dsloc_map)
