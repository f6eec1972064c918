# GG-CNN: network description, weight importers, inference backends (ggcnn_net),
# and the detector plugin built on them.
find_package(OneDNN REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

file(GLOB GGCNN_NET_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc")
add_library(ggcnn_net STATIC ${GGCNN_NET_SOURCES})
target_include_directories(ggcnn_net PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_include_directories(ggcnn_net SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ggcnn_net PUBLIC ggtwin::core PRIVATE OneDNN::dnnl ${HDF5_C_LIBRARIES})
ggtwin_target_warnings(ggcnn_net)
