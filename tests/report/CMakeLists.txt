# The run viewer's C++ side (docs/viewer.md): packing, streaming readers, page, data.
skinsim_test_folder(LIBS skinsim::report skinsim::scenario skinsim::traces ZLIB::ZLIB)
