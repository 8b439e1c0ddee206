# 3D view sources (relative to ui/).
set(HEXAMILL_UI_VIEW3D_SOURCES
    view3d/gl_probe.cpp view3d/gl_probe.h
    view3d/machine_scene.cpp view3d/machine_scene.h
    view3d/machine_view3d.cpp view3d/machine_view3d.h
    view3d/orbit_camera.cpp view3d/orbit_camera.h
    view3d/path_entity.cpp view3d/path_entity.h
    view3d/path_geometry.cpp view3d/path_geometry.h
    view3d/path_lod.cpp view3d/path_lod.h
    view3d/scene_nodes.cpp view3d/scene_nodes.h
    view3d/stock_entity.cpp view3d/stock_entity.h
    view3d/workspace_entity.cpp view3d/workspace_entity.h
    view3d/workspace_mesh.cpp view3d/workspace_mesh.h
)
