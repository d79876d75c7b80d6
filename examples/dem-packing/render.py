import pyvista as pv, sys
pv.OFF_SCREEN = True
r = pv.get_reader(sys.argv[1]); r.set_active_time_point(len(r.time_values)-1)
m = r.read()
if isinstance(m, pv.MultiBlock): m = m.combine()
b = pv.read(sys.argv[2])
p = pv.Plotter(off_screen=True, window_size=(500, 800))
p.add_mesh(b, style="wireframe", color="gray", opacity=0.3)
g = m.glyph(geom=pv.Sphere(radius=0.5, theta_resolution=8, phi_resolution=8), scale="diameter", orient=False)
p.add_mesh(g, scalars="velocity", cmap="viridis")
p.camera_position = [(0.0, -0.3, 0.0), (-0.02, 0, 0), (1, 0, 0)]
p.screenshot(sys.argv[3])
print(m.n_points, "particles")
