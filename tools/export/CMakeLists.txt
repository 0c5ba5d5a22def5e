# KML, GeoJSON and CSV exports of an assessment (hand-written XML/JSON; no HDF5 here).
add_library(fp_export STATIC features.cpp text.cpp kml.cpp geojson.cpp csv.cpp)
target_include_directories(fp_export PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(fp_export PUBLIC fp_assessment fp_link)
