# The outside world: ISD JSON, GDAL rasters, text. No geometry.
swath_add_layer(io)
target_link_libraries(swath_io PUBLIC swath::kernels nlohmann_json::nlohmann_json GDAL::GDAL)
