# Python binding: the SWIG module porebed.capi (porebed.i, with numpy.i) and the pure-Python
# package porebed (porebed/*.py) over it. Included only when PB_WITH_PYTHON is ON.
#
# The build tree holds an importable package, ${PB_PYTHON_BUILD_DIR}/porebed/ = the .py files of
# porebed/ (copied at build time), capi.py and _capi.<soabi>.so, so that
#   PYTHONPATH=<build>/python python3 -c "import porebed"
# works without installing. Installed, the package goes to PB_PYTHON_INSTALL_DIR.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(SWIG 4 REQUIRED)
include(UseSWIG)

set(PB_PYTHON_BUILD_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL
    "Directory to put on PYTHONPATH to import porebed from the build tree")
set(_pb_py_package_dir "${PB_PYTHON_BUILD_DIR}/porebed")

set(PB_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the porebed Python package is installed (relative to the prefix, or absolute)")

# numpy.i ships with numpy (Debian: python3-numpy) next to its C headers.
find_path(PB_NUMPY_I_DIR numpy.i
  HINTS "${Python3_NumPy_INCLUDE_DIRS}/numpy"
        "/usr/lib/python3/dist-packages/numpy/core/include/numpy"
  DOC "Directory holding numpy.i")
if(NOT PB_NUMPY_I_DIR)
  message(FATAL_ERROR "numpy.i not found (looked in ${Python3_NumPy_INCLUDE_DIRS}/numpy); "
                      "set PB_NUMPY_I_DIR to the directory holding it")
endif()

# ---- the SWIG module -------------------------------------------------------------------------
set(_pb_swig_source "${CMAKE_CURRENT_SOURCE_DIR}/porebed.i")
set_property(SOURCE "${_pb_swig_source}" PROPERTY SWIG_MODULE_NAME capi)
set_property(SOURCE "${_pb_swig_source}" PROPERTY USE_TARGET_INCLUDE_DIRECTORIES TRUE)
set_property(SOURCE "${_pb_swig_source}" PROPERTY INCLUDE_DIRECTORIES "${PB_NUMPY_I_DIR}")
# Regenerate when porebed.h, numpy.i, ... change, not only porebed.i.
set_property(SOURCE "${_pb_swig_source}" PROPERTY USE_SWIG_DEPENDENCIES TRUE)

swig_add_library(porebed_python
  TYPE MODULE
  LANGUAGE python
  OUTPUT_DIR "${_pb_py_package_dir}"                   # capi.py
  OUTFILE_DIR "${CMAKE_CURRENT_BINARY_DIR}/swig"       # the generated C wrapper
  SOURCES "${_pb_swig_source}")

target_link_libraries(porebed_python PRIVATE porebed Python3::Module Python3::NumPy)
# The generated C is not ours to keep warning-free; never let a global -Werror fail it.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(porebed_python PRIVATE -Wno-error)
endif()

if(Python3_SOABI)
  set(_pb_py_suffix ".${Python3_SOABI}${CMAKE_SHARED_MODULE_SUFFIX}")
else()
  set(_pb_py_suffix "${CMAKE_SHARED_MODULE_SUFFIX}")
endif()

# RPATH: the build tree's lib/ while building; installed, the libdir relative to the package.
if(IS_ABSOLUTE "${PB_PYTHON_INSTALL_DIR}")
  set(_pb_py_install_full "${PB_PYTHON_INSTALL_DIR}")
else()
  set(_pb_py_install_full "${CMAKE_INSTALL_PREFIX}/${PB_PYTHON_INSTALL_DIR}")
endif()
file(RELATIVE_PATH _pb_py_to_libdir "${_pb_py_install_full}/porebed" "${CMAKE_INSTALL_FULL_LIBDIR}")
if(_pb_py_to_libdir STREQUAL "")
  set(_pb_py_to_libdir ".")
endif()

# A wheel (pip install ., bindings/python/build_backend) ships libporebed.so.<abi> inside the
# package next to the module, and sets this to $ORIGIN.
set(PB_PYTHON_INSTALL_RPATH "" CACHE STRING
    "RPATH of the installed module (empty: the libdir relative to the installed package)")
if(PB_PYTHON_INSTALL_RPATH)
  set(_pb_py_install_rpath "${PB_PYTHON_INSTALL_RPATH}")
else()
  set(_pb_py_install_rpath "\$ORIGIN/${_pb_py_to_libdir}")
endif()

set_target_properties(porebed_python PROPERTIES
  OUTPUT_NAME capi                 # _capi<suffix>, as capi.py imports it (UseSWIG adds "_")
  SUFFIX "${_pb_py_suffix}"
  LIBRARY_OUTPUT_DIRECTORY "${_pb_py_package_dir}"
  BUILD_RPATH "${PROJECT_BINARY_DIR}/lib"
  INSTALL_RPATH "${_pb_py_install_rpath}"
  C_VISIBILITY_PRESET hidden)      # SWIG marks PyInit__capi itself as exported

# ---- the pure-Python package, copied into the build tree at build time ----------------------
# With the type stubs (*.pyi) and their PEP 561 marker (py.typed).
file(GLOB _pb_py_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/porebed/*.py"
     "${CMAKE_CURRENT_SOURCE_DIR}/porebed/*.pyi" "${CMAKE_CURRENT_SOURCE_DIR}/porebed/py.typed")
set(_pb_py_copies "")
foreach(_src IN LISTS _pb_py_sources)
  get_filename_component(_name "${_src}" NAME)
  set(_dst "${_pb_py_package_dir}/${_name}")
  add_custom_command(OUTPUT "${_dst}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${_pb_py_package_dir}"
    COMMAND ${CMAKE_COMMAND} -E copy "${_src}" "${_dst}"
    DEPENDS "${_src}"
    COMMENT "Copying porebed/${_name} to the build tree"
    VERBATIM)
  list(APPEND _pb_py_copies "${_dst}")
endforeach()
add_custom_target(porebed_python_package ALL DEPENDS ${_pb_py_copies})
add_dependencies(porebed_python porebed_python_package)

# ---- install ---------------------------------------------------------------------------------
install(TARGETS porebed_python
        LIBRARY DESTINATION "${PB_PYTHON_INSTALL_DIR}/porebed" COMPONENT python)
install(FILES ${_pb_py_sources} "${_pb_py_package_dir}/capi.py"
        DESTINATION "${PB_PYTHON_INSTALL_DIR}/porebed" COMPONENT python)
