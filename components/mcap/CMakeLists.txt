# sonoservo_mcap: the MCAP container format (write indexed, chunked, compressed files; read them
# back with every CRC checked). DDS-free; the recorder and player (components/recording) use it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)

add_library(sonoservo_mcap
  src/records.cpp
  src/compression.cpp
  src/file_sink.cpp
  src/writer.cpp
  src/reader.cpp
)
target_include_directories(sonoservo_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sonoservo_mcap PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
