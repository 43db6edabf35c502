"duration_s",
