# The Python module `import apibrm` (pybind11 over apibrm::experiments, apibrm::theory and
# apibrm::core; no second implementation). One extension module in <build>/python, so
# PYTHONPATH=<build>/python imports it from the build tree; `cmake --install` puts it in
# APIBRM_PYTHON_INSTALL_DIR under the prefix (the component "python").
pybind11_add_module(apibrm_python MODULE NO_EXTRAS
  module.cc convert.cc domains.cc learner.cc solvers.cc theory.cc theory_samples.cc)
set_target_properties(apibrm_python PROPERTIES OUTPUT_NAME apibrm LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(apibrm_python PRIVATE apibrm::experiments apibrm_warnings)
target_compile_definitions(apibrm_python PRIVATE APIBRM_VERSION_STRING="${PROJECT_VERSION}")

# Debian's interpreter reads <prefix>/lib/python3.X/dist-packages; others site-packages.
if(EXISTS /etc/debian_version)
  set(_apibrm_site dist-packages)
else()
  set(_apibrm_site site-packages)
endif()
set(APIBRM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_apibrm_site}"
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS apibrm_python LIBRARY DESTINATION ${APIBRM_PYTHON_INSTALL_DIR} COMPONENT python)
