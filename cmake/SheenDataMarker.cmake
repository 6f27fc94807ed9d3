# sheen_write_data_marker(DIR): the build tree's data-folder marker
# (harness/util/data_dir.h) in DIR, for the binaries built there: the source
# tree's path relative to DIR, so nothing absolute is compiled into a binary
# and a build moved together with its source tree still finds its data.
function(sheen_write_data_marker dir)
  file(RELATIVE_PATH source ${dir} ${PROJECT_SOURCE_DIR})
  if(source STREQUAL "")
    set(source ".")
  endif()
  file(CONFIGURE OUTPUT ${dir}/sheen-data-dir CONTENT "${source}\n")
endfunction()
