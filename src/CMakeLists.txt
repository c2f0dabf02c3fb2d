# Each module is a folder; its .cpp files are globbed so that adding a file needs no edit here.
set(DEM_MODULES core state contact neighbor geometry motion bodies engine engine/detail io config scenes observe run convert)
set(DEM_SOURCES "")
foreach(module ${DEM_MODULES})
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND DEM_SOURCES ${module_sources})
endforeach()
# The input library (strict YAML reading, checked map access) is shared with vibro_twoblock.
set(INPUT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/config/yaml_access.cpp)
list(REMOVE_ITEM DEM_SOURCES ${INPUT_SOURCES})
add_library(vibro_input STATIC ${INPUT_SOURCES})
target_include_directories(vibro_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vibro_input PUBLIC Eigen3::Eigen yaml-cpp vibro_flags PRIVATE vibro_warnings)

add_library(vibro_dem STATIC ${DEM_SOURCES})
add_dependencies(vibro_dem vibro_version)
target_include_directories(vibro_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${VIBRO_GENERATED_DIR})
target_link_libraries(vibro_dem PUBLIC vibro_input Eigen3::Eigen yaml-cpp hdf5::hdf5 OpenSSL::Crypto vibro_flags
                      PRIVATE vibro_warnings)
target_include_directories(vibro_dem SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
if(VIBRO_OPENMP)
  target_link_libraries(vibro_dem PUBLIC OpenMP::OpenMP_CXX)
endif()

file(GLOB TWOBLOCK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/twoblock/*.cpp)
add_library(vibro_twoblock STATIC ${TWOBLOCK_SOURCES})
target_include_directories(vibro_twoblock PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vibro_twoblock PUBLIC vibro_input Boost::headers yaml-cpp vibro_flags PRIVATE vibro_warnings)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
add_executable(vibro ${APP_SOURCES})
target_link_libraries(vibro PRIVATE vibro_dem vibro_twoblock CLI11::CLI11 vibro_warnings)
set_target_properties(vibro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
