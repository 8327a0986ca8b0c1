"""Pure numpy/shapely geometry: angles, rigid transforms, polygons."""
