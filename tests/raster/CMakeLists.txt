# filled by the raster work
