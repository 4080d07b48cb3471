# SPDX-License-Identifier: GPL-3.0-or-later
# Scene JSON (with the file's extras), trace CSV, run summary JSON.
posturelab_engine_library(io PUBLIC posturelab_sim nlohmann_json::nlohmann_json PRIVATE posturelab_world)
