sg_add_test(test_png_io test_png_io.cpp LIBS sensegraph_render)
