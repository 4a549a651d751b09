# The HTML report's page (docs/report.md): web/src bundled with three.js and d3 (npm, pinned by
# package-lock.json) by esbuild into build/web/report.html, which `suspopt report` fills with a
# result's data. npm installs into the build tree only; the source tree holds no node_modules.
# Not in the sanitizer and fuzz trees, whose report tests use a template of their own.
find_program(SUSPOPT_NODE node)
find_program(SUSPOPT_NPM npm)
if(NOT SUSPOPT_NODE OR NOT SUSPOPT_NPM)
  message(STATUS "suspopt: no HTML report page (needs Node.js and npm)")
  set(SUSPOPT_REPORT_PAGE_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(SUSPOPT_REPORT_PAGE_BUILT ON PARENT_SCOPE)

set(web_dir ${PROJECT_BINARY_DIR}/web)
set(SUSPOPT_WEB_MODULES ${web_dir}/node_modules PARENT_SCOPE)
foreach(file package.json package-lock.json build.mjs)
  configure_file(${file} ${web_dir}/${file} COPYONLY)
endforeach()
# Install scripts are not run: esbuild's binary comes as its platform package, three.js, d3,
# Playwright's driver and pngjs need none.
add_custom_command(
  OUTPUT ${web_dir}/node_modules/.package-lock.json
  COMMAND ${SUSPOPT_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  DEPENDS ${web_dir}/package.json ${web_dir}/package-lock.json
  WORKING_DIRECTORY ${web_dir}
  COMMENT "npm ci: three.js, d3, esbuild for the report page"
  VERBATIM)
file(GLOB page_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${web_dir}/report.html
  COMMAND ${SUSPOPT_NODE} ${web_dir}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR} ${web_dir}/report.html
  DEPENDS ${web_dir}/node_modules/.package-lock.json ${web_dir}/build.mjs report.html report.css
          ${page_sources}
  COMMENT "esbuild: the report page web/report.html"
  VERBATIM)
add_custom_target(suspopt_report_page ALL DEPENDS ${web_dir}/report.html)
install(FILES ${web_dir}/report.html DESTINATION ${CMAKE_INSTALL_DATADIR}/suspopt/web)
