# What `cmake --install` puts where, and the .deb (cpack -G DEB). Included by the top-level
# CMakeLists.txt after the targets exist.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS moro-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The library and its headers, with a CMake package: find_package(moro), moro::moro.
install(TARGETS moro EXPORT moroTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/moro DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
set(MORO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/moro)
install(EXPORT moroTargets NAMESPACE moro:: DESTINATION ${MORO_CMAKE_DIR})
configure_package_config_file(cmake/moroConfig.cmake.in ${PROJECT_BINARY_DIR}/moroConfig.cmake
                              INSTALL_DESTINATION ${MORO_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/moroConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/moroConfig.cmake ${PROJECT_BINARY_DIR}/moroConfigVersion.cmake
        DESTINATION ${MORO_CMAKE_DIR})

# Completion scripts, written by the built moro-cli from its own CLI11 app.
set(MORO_COMPLETIONS ${PROJECT_BINARY_DIR}/completions)
set(MORO_COMPLETION_FILES)
foreach(shell bash zsh fish)
  set(out ${MORO_COMPLETIONS}/moro-cli.${shell})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${MORO_COMPLETIONS}
    COMMAND sh -c "\"$1\" completion ${shell} > \"$2\"" sh $<TARGET_FILE:moro-cli> ${out}
    DEPENDS moro-cli
    COMMENT "moro-cli completion ${shell}"
    VERBATIM)
  list(APPEND MORO_COMPLETION_FILES ${out})
endforeach()
add_custom_target(completions ALL DEPENDS ${MORO_COMPLETION_FILES})
install(FILES ${MORO_COMPLETIONS}/moro-cli.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME moro-cli)
install(FILES ${MORO_COMPLETIONS}/moro-cli.zsh DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions
        RENAME _moro-cli)
install(FILES ${MORO_COMPLETIONS}/moro-cli.fish DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)

# The man page is docs/cli.md itself (each "## `moro-cli X`" becomes a section), so the two
# cannot drift; pandoc is in scripts/install-deps.sh, and scripts/test_install.sh requires it.
find_program(PANDOC pandoc)
if(PANDOC)
  configure_file(cmake/moro-cli.1.md.in ${PROJECT_BINARY_DIR}/moro-cli.1.md @ONLY)
  set(MORO_MAN ${PROJECT_BINARY_DIR}/moro-cli.1)
  add_custom_command(
    OUTPUT ${MORO_MAN}
    COMMAND ${PANDOC} --standalone --to=man --shift-heading-level-by=-1 --output=${MORO_MAN}
            ${PROJECT_BINARY_DIR}/moro-cli.1.md ${PROJECT_SOURCE_DIR}/docs/cli.md
    DEPENDS ${PROJECT_SOURCE_DIR}/docs/cli.md ${PROJECT_BINARY_DIR}/moro-cli.1.md
    COMMENT "man page moro-cli.1 from docs/cli.md"
    VERBATIM)
  add_custom_target(man ALL DEPENDS ${MORO_MAN})
  install(FILES ${MORO_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "pandoc not found: no man page (scripts/install-deps.sh installs it)")
endif()

# cpack -G DEB: package moro-cli, depending on the shared libraries its programs link.
set(CPACK_PACKAGE_NAME moro-cli)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "differential kinematics of serial robot arms (command line and C++ library)")
set(CPACK_PACKAGE_CONTACT "moro-cli maintainers <moro-cli@localhost>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# What a project using the packaged library (find_package(moro)) needs besides.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libyaml-cpp-dev")
find_program(DPKG_SHLIBDEPS dpkg-shlibdeps)
if(DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "dpkg-shlibdeps not found: the .deb will list no library dependencies")
endif()
include(CPack)
