# sinew_viewer: `sinew view` - any result folder (sinew id, a batch trial,
# sinew simulate --model, a scene run) as one offline HTML page drawn with
# three.js (Debian libjs-three, inlined into the page). Rebuilds the model on the
# engine to recompute body poses and NGV muscle paths per frame.
find_path(SINEW_THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "folder of three.min.js and examples/js/controls/OrbitControls.js (Debian libjs-three)")
if(NOT SINEW_THREE_JS_DIR)
  message(WARNING "three.js (Debian libjs-three) not found: `sinew view` will fail until it is installed "
                  "(scripts/install-deps.sh)")
  set(SINEW_THREE_JS_DIR /usr/share/javascript/three)
endif()
file(GLOB SINEW_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sinew_viewer ${SINEW_VIEWER_SOURCES})
target_include_directories(sinew_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(sinew_viewer PRIVATE SINEW_THREE_JS_DIR="${SINEW_THREE_JS_DIR}")
target_link_libraries(sinew_viewer PUBLIC sinew_engine nlohmann_json::nlohmann_json)
