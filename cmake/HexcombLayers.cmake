# The library's layers, lowest first, and the layers each may use.  One table
# for both the link graph (CMakeLists.txt: hexcomb_<layer> links exactly these)
# and the include check (check_layers.cmake: a file of include/hexcomb/<layer>/
# or src/<layer>/ includes only its own layer and these).
#
# repair, geometry and io are siblings: none uses another.  strategy uses
# repair but neither geometry nor io (strategies are combinatorial and never
# parse files).  mesher is
# the facade that picks strategies, composes them (auto's shell around a
# core) and certifies the result.  cli is the program, not a library layer;
# it may use every layer.
set(HEXCOMB_LAYERS kernel surface volume repair geometry io strategy mesher)
set(HEXCOMB_LAYER_USES_kernel)
set(HEXCOMB_LAYER_USES_surface kernel)
set(HEXCOMB_LAYER_USES_volume kernel surface)
set(HEXCOMB_LAYER_USES_repair kernel surface volume)
set(HEXCOMB_LAYER_USES_geometry kernel surface volume)
set(HEXCOMB_LAYER_USES_io kernel surface volume)
set(HEXCOMB_LAYER_USES_strategy kernel surface volume repair)
set(HEXCOMB_LAYER_USES_mesher kernel surface volume repair geometry strategy)
set(HEXCOMB_LAYER_USES_cli ${HEXCOMB_LAYERS})
