# rgbd_fast_link(TARGET...): link these executables with GNU gold where the toolchain has it.
#
# Why: an executable here links about 200 shared libraries (PCL pulls in VTK, Open3D its own closure), and
# GNU ld (bfd) spends most of a link resolving their symbols: rgbd_tests_methods took 10.9 s with bfd and
# 0.9 s with gold on a 2-vCPU EPYC, the same objects and libraries. The links come last in a clean build, after
# every compile, so they sit on its critical path. Linking does not change the code the compiler generated;
# RGBD_FAST_LINK=OFF links with the toolchain's default linker.
include_guard(GLOBAL)
include(CheckLinkerFlag)
option(RGBD_FAST_LINK "link executables with GNU gold when the toolchain supports -fuse-ld=gold" ON)
if(RGBD_FAST_LINK)
  check_linker_flag(CXX "-fuse-ld=gold" RGBD_HAVE_GOLD)
endif()

function(rgbd_fast_link)
  if(RGBD_FAST_LINK AND RGBD_HAVE_GOLD)
    foreach(target ${ARGN})
      target_link_options(${target} PRIVATE -fuse-ld=gold)
    endforeach()
  endif()
endfunction()
