# ASan + UBSan for the whole build when RODFORGE_SANITIZE=ON (CI runs the test suite this way).
if(RODFORGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan Eigen stops trusting malloc's 16-byte alignment and allocates its matrices with an offset
  # header instead, so a matrix allocated by a unit built without ASan (RODFORGE_REUSE_HEAVY_UNITS_FROM) and
  # freed by one built with it is a heap-buffer-overflow. ASan's malloc is 16-byte aligned on x86-64 like
  # glibc's, so both kinds of unit can use plain malloc.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
