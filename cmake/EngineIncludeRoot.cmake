# SPDX-License-Identifier: GPL-3.0-or-later
# posturelab_engine_include_root(<engine-source-dir> <out-var>): the folder to put on the include
# path so that engine headers are found as "posturelab/<folder>/<file>.hpp" — the spelling the
# engine, the fronts and consumers of the installed package share. It is <build>/include, where
# posturelab is a symbolic link, made at configure time, to the engine's source folder (the
# installed tree has the real folder <prefix>/include/posturelab/).
function(posturelab_engine_include_root engine_dir out_var)
  set(root ${CMAKE_BINARY_DIR}/include)
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${engine_dir} ${root}/posturelab SYMBOLIC RESULT failed)
  if(failed)
    message(FATAL_ERROR "cannot link ${root}/posturelab to ${engine_dir}: ${failed}")
  endif()
  set(${out_var} ${root} PARENT_SCOPE)
endfunction()
