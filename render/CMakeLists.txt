# SPDX-License-Identifier: BSD-3-Clause
# mrs::render: SVG pictures of designs (isometric cubes, 2-D layouts, plan frames) and small line/bar charts.
mrs_add_layer(NAME render PUBLIC_DEPS mrs::graph PRIVATE_DEPS fmt::fmt)
