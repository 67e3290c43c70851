# libFuzzer targets (configure with clang and -DSINEW_FUZZ=ON; docs/reliability.md):
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSINEW_FUZZ=ON
# Only the parser libraries are built (sinew_models with sinew_muscles, sinew_wrapping,
# sinew_batch_records) plus the scene parser sources of forward/; every TU is
# instrumented for coverage (fuzzer-no-link) and ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SINEW_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
endif()
set(SINEW_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
add_compile_options(-fsanitize=fuzzer-no-link ${SINEW_FUZZ_SAN})
add_link_options(${SINEW_FUZZ_SAN})

add_subdirectory(${PROJECT_SOURCE_DIR}/core ${CMAKE_BINARY_DIR}/core)
add_subdirectory(${PROJECT_SOURCE_DIR}/wrapping ${CMAKE_BINARY_DIR}/wrapping)
add_subdirectory(${PROJECT_SOURCE_DIR}/muscles ${CMAKE_BINARY_DIR}/muscles)  # models uses its Millard curve struct
add_subdirectory(${PROJECT_SOURCE_DIR}/models ${CMAKE_BINARY_DIR}/models)
# The Simbody-free half of batch/ (manifest, metrics and summary files).
file(GLOB SINEW_FUZZ_BATCH_RECORDS ${PROJECT_SOURCE_DIR}/batch/src/records/*.cpp)
add_library(sinew_batch_records STATIC ${SINEW_FUZZ_BATCH_RECORDS})
target_include_directories(sinew_batch_records PUBLIC ${PROJECT_SOURCE_DIR}/batch/include)
target_link_libraries(sinew_batch_records PUBLIC sinew_models)

# Shape registry of `sinew wrap` (analytic + numeric shapes), shared by the scene targets.
add_library(sinew_fuzz_scene STATIC
  ${PROJECT_SOURCE_DIR}/forward/src/wrap_scene.cpp ${PROJECT_SOURCE_DIR}/forward/src/wrap_shapes_numeric.cpp)
target_include_directories(sinew_fuzz_scene PUBLIC ${PROJECT_SOURCE_DIR}/forward/include)
target_link_libraries(sinew_fuzz_scene PUBLIC sinew_wrapping sinew_models nlohmann_json::nlohmann_json)

function(sinew_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

sinew_add_fuzzer(fuzz_osim)
target_link_libraries(fuzz_osim PRIVATE sinew_models)
sinew_add_fuzzer(fuzz_actuators)
target_link_libraries(fuzz_actuators PRIVATE sinew_models)
target_compile_definitions(fuzz_actuators PRIVATE SINEW_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
sinew_add_fuzzer(fuzz_storage)
target_link_libraries(fuzz_storage PRIVATE sinew_models)
sinew_add_fuzzer(fuzz_wrap_scene)
target_link_libraries(fuzz_wrap_scene PRIVATE sinew_fuzz_scene)
sinew_add_fuzzer(fuzz_ngv)
target_link_libraries(fuzz_ngv PRIVATE sinew_wrapping)
# The manifest parser (batch/src/records/manifest.cpp, no Simbody).
sinew_add_fuzzer(fuzz_manifest)
target_link_libraries(fuzz_manifest PRIVATE sinew_batch_records)
# simulate_scene.cpp only parses JSON but its header includes Simbody.h: headers
# only (no Simbody libraries), compiled without NDEBUG as everything that sees
# Simbody (engine/CMakeLists.txt says why).
sinew_add_fuzzer(fuzz_sim_scene ${PROJECT_SOURCE_DIR}/forward/src/simulate_scene.cpp)
target_include_directories(fuzz_sim_scene PRIVATE ${PROJECT_SOURCE_DIR}/engine/include ${PROJECT_SOURCE_DIR}/forward/include)
target_include_directories(fuzz_sim_scene SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(fuzz_sim_scene PRIVATE -UNDEBUG)
target_link_libraries(fuzz_sim_scene PRIVATE sinew_fuzz_scene sinew_models)
