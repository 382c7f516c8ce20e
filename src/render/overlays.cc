#include "render/overlays.h"

#include <cmath>

#include "plot/palette.h"

namespace swarmnav::render {

Rgba RobotRgba(int index, float a) {
  const plot::Rgb c = plot::RobotColor(index);
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), a};
}

namespace {

// Returns the next free user geom, initialised as decoration with colour `c`, or nullptr when full.
mjvGeom* NewGeom(mjvScene* scn, int type, const mjtNum size[3], const mjtNum pos[3], Rgba c, int& dropped) {
  if (scn->ngeom >= scn->maxgeom) {
    ++dropped;
    return nullptr;
  }
  mjvGeom* g = scn->geoms + scn->ngeom++;
  const float rgba[4] = {c.r, c.g, c.b, c.a};
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  return g;
}

void AddConnector(mjvScene* scn, int type, double width, const double a[3], const double b[3], Rgba c,
                  int& dropped) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  if (dx * dx + dy * dy + dz * dz < 1e-12) return;  // a zero-length connector has no orientation
  const mjtNum zero[3] = {0, 0, 0};
  mjvGeom* g = NewGeom(scn, type, zero, zero, c, dropped);
  if (g) mjv_connector(g, type, width, a, b);
}

void AddDisc(mjvScene* scn, Vec2 p, double radius, double z, Rgba c, int& dropped) {
  const mjtNum size[3] = {radius, radius, 0.004};
  const mjtNum pos[3] = {p.x, p.y, z + 0.004};
  NewGeom(scn, mjGEOM_CYLINDER, size, pos, c, dropped);
}

}  // namespace

int AddOverlays(const Overlays& o, mjvScene* scn) {
  int dropped = 0;
  for (const GoalMarker& g : o.goals) AddDisc(scn, g.position, g.radius, o.floor_z, g.color, dropped);
  for (const Trail& t : o.trails) {
    const bool lines = t.line_width > 0.0;
    for (size_t i = 1; i < t.points.size(); ++i)
      AddConnector(scn, lines ? mjGEOM_LINE : mjGEOM_CAPSULE, lines ? t.line_width : t.width, t.points[i - 1].data(),
                   t.points[i].data(), t.color, dropped);
  }
  for (const PointMarker& p : o.points) {
    const mjtNum size[3] = {p.radius, p.radius, p.radius};
    const mjtNum pos[3] = {p.position[0], p.position[1], p.position[2]};
    NewGeom(scn, mjGEOM_SPHERE, size, pos, p.color, dropped);
  }
  for (const NeighbourMarker& n : o.neighbours) {
    AddDisc(scn, n.center, n.radius, o.floor_z + 0.01, n.color, dropped);
    const double z = o.floor_z + 0.05;
    const double a[3] = {n.center.x, n.center.y, z};
    const double b[3] = {n.center.x + n.velocity.x, n.center.y + n.velocity.y, z};
    Rgba solid = n.color;
    solid.a = 1.0f;
    AddConnector(scn, mjGEOM_ARROW, 0.02, a, b, solid, dropped);
    if (n.show_cone) {
      const Vec2 apex = n.origin + n.cone.apex;
      for (Vec2 dir : {n.cone.left, n.cone.right}) {
        const Vec2 end = apex + Normalized(dir) * n.cone_length;
        const double p0[3] = {apex.x, apex.y, z}, p1[3] = {end.x, end.y, z};
        AddConnector(scn, mjGEOM_CAPSULE, 0.01, p0, p1, solid, dropped);
      }
    }
  }
  return dropped;
}

}  // namespace swarmnav::render
