# The graceloop executable: main.cpp plus one file per subcommand (cmd_*.cpp), each of
# which registers itself (see command.hpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(graceloop main.cpp command.cpp ${command_sources})
target_include_directories(graceloop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The program's files only parse command lines and call the libraries (-O3), so they are
# compiled at -O1: CLI11, header-only, is most of each file's compile time, and -O1 takes two thirds of -O3's
# (docs/performance.md, "Test suite and CI").
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  target_compile_options(graceloop PRIVATE -O1)
endif()
file(GLOB domain_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/*)
set(domain_libs "")
foreach(dir ${domain_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name STREQUAL "testing")
    list(APPEND domain_libs graceloop::${name})
  endif()
endforeach()
target_link_libraries(graceloop PRIVATE ${domain_libs} CLI11::CLI11)
# An installed prefix is complete (core/install.hpp): the executable, the report scripts and
# what they import, the default configs and jobs, the documentation.
install(TARGETS graceloop)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/report.py ${PROJECT_SOURCE_DIR}/tools/plot_lut.py
                 ${PROJECT_SOURCE_DIR}/tools/plot_gfr_degree_rms.py ${PROJECT_SOURCE_DIR}/tools/plot_noise_asd.py
                 ${PROJECT_SOURCE_DIR}/tools/graceloop_layout.py
                 ${PROJECT_SOURCE_DIR}/tools/compare-runs ${PROJECT_SOURCE_DIR}/tools/slim-gfr ${PROJECT_SOURCE_DIR}/tools/gfr-maps
                 ${PROJECT_SOURCE_DIR}/tools/fetch-data
        DESTINATION ${CMAKE_INSTALL_DATADIR}/graceloop/tools)
# The report's package, which tools/report.py runs (its modules; no byte-code caches).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/graceloop_report DESTINATION ${CMAKE_INSTALL_DATADIR}/graceloop/tools
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
# The declared file layout the Python tools read (`graceloop layout --json`, io/layout.hpp).
install(FILES ${PROJECT_SOURCE_DIR}/tools/layout.json DESTINATION ${CMAKE_INSTALL_DATADIR}/graceloop/tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/jobs DESTINATION ${CMAKE_INSTALL_DATADIR}/graceloop)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
