# Pure functions over boxes and per-frame results. No OpenCV, no I/O of images; the layer at the
# bottom of the harness (harness/CMakeLists.txt): it includes nothing of the repository but
# itself.
rgbdbench_layer(metrics DIR metrics)
