# librdfl.so (target rdfl_shared, alias and exported name rdfl::rdfl): the whole engine
# as one shared library, linked by build/rdfl and by every plugin.
#
# Why one shared library: a plugin's domains must land in the host's registry singleton
# (DomainRegistry::Global()) and use the host's solvers. With the engine in one .so,
# the host and every plugin resolve those symbols to the same copy, and plugins link
# normally (no -rdynamic host whose exported set depends on what main() happened to
# pull from static archives). The per-folder static libraries stay: they are what the
# folders build (PIC objects), and rdfl_tests / rdfl_benchmarks keep linking them.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RDFL_ENGINE_LIBRARIES rdfl_cli rdfl_reproduce rdfl_report rdfl_sweep rdfl_api rdfl_method rdfl_io rdfl_domains
  rdfl_autodiff rdfl_solvers rdfl_core)
add_library(rdfl_shared SHARED ${PROJECT_SOURCE_DIR}/core/plugin_host.cc)
add_library(rdfl::rdfl ALIAS rdfl_shared)
# --whole-archive: keep every object, not only those the (empty) library references.
target_link_libraries(rdfl_shared PRIVATE -Wl,--whole-archive ${RDFL_ENGINE_LIBRARIES} -Wl,--no-whole-archive)
target_include_directories(rdfl_shared PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rdfl>)
target_include_directories(rdfl_shared SYSTEM PUBLIC $<BUILD_INTERFACE:${CERES_JET_INCLUDE_DIR}>)
target_link_libraries(rdfl_shared PUBLIC Eigen3::Eigen)
# A sanitized engine must be linked by sanitized plugins: Eigen switches to its own
# aligned allocator under AddressSanitizer (no __SANITIZE_ADDRESS__ → plain malloc), so a
# vector allocated in an uninstrumented plugin and freed in the engine is a heap error.
# Plugins are linked with -z defs: an undefined symbol is a link error, not a dlopen
# failure later. A model class whose .cc forgets RDFL_DEFINE_MODEL_CLASS_SCALARS then
# fails to link naming TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS (core/model_class.h).
# Not under the sanitizers, whose runtime symbols a shared object leaves to the host, and
# not for a module that sets RDFL_ALLOW_UNDEFINED (the Python extension: the interpreter
# provides the Python C API when it loads it).
if(NOT RDFL_SANITIZE)
  target_link_options(rdfl_shared INTERFACE
    $<$<AND:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,MODULE_LIBRARY>,$<NOT:$<BOOL:$<TARGET_PROPERTY:RDFL_ALLOW_UNDEFINED>>>>:-Wl,-z,defs>)
endif()
if(RDFL_SANITIZE)
  target_compile_options(rdfl_shared INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rdfl_shared INTERFACE -fsanitize=address,undefined)
endif()
set_target_properties(rdfl_shared PROPERTIES
  OUTPUT_NAME rdfl EXPORT_NAME rdfl
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The installed rdfl finds the installed librdfl.so next to it.
set_target_properties(rdfl PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS rdfl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS rdfl_shared EXPORT rdflTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The plugin-facing headers: the vocabulary (core/) and the domain helpers
# (domains/common/: grids, multilinear interpolation, count MLE). Solvers, autodiff and
# experiments stay private so plugins depend on the smallest surface.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rdfl/core
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/domains/common/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rdfl/domains/common
  FILES_MATCHING PATTERN "*.h")
install(EXPORT rdflTargets NAMESPACE rdfl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdfl)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rdflConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rdflConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdfl PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rdflConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rdflConfig.cmake ${PROJECT_BINARY_DIR}/rdflConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rdfl)
