# The pure-Python part of the `detailmapping` package: it sits beside the wrapped modules
# in the build tree and in the install tree.
set(detailmapping_python_files __init__.py)
foreach (file IN LISTS detailmapping_python_files)
  configure_file(detailmapping/${file}
    "${CMAKE_BINARY_DIR}/${detailmapping_python_destination}/detailmapping/${file}" COPYONLY)
  install(FILES detailmapping/${file}
    DESTINATION "${detailmapping_python_destination}/detailmapping"
    COMPONENT python)
endforeach ()
