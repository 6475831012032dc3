image: ros_map_ok.pgm
origin: [0.0, 0.0, 0.0]
