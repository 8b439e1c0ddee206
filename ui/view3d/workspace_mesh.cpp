#include "ui/view3d/workspace_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hexamill::ui {

namespace {

/// The margin field padded by one unreachable layer on every side.
class Field
{
public:
    explicit Field(const validate::Workspace &ws)
        : m_ws(ws)
        , m_outside(-0.5f * float(ws.stepMm))
    {}

    /// Margin at grid index (x, y, z), each in [-1, n].
    float at(int x, int y, int z) const
    {
        if (x < 0 || y < 0 || z < 0 || x >= m_ws.nx || y >= m_ws.ny || z >= m_ws.nz)
            return m_outside;
        const float m = m_ws.margin[m_ws.index(x, y, z)];
        return std::isnan(m) ? m_outside : m;
    }

    /// Central-difference gradient of the margin [mm/mm] at grid index (x, y, z).
    Eigen::Vector3f gradient(int x, int y, int z) const
    {
        const float h = float(2.0 * m_ws.stepMm);
        return Eigen::Vector3f(at(x + 1, y, z) - at(x - 1, y, z), at(x, y + 1, z) - at(x, y - 1, z),
                               at(x, y, z + 1) - at(x, y, z - 1))
               / h;
    }

    Eigen::Vector3f point(int x, int y, int z) const { return m_ws.point(x, y, z).cast<float>(); }

private:
    const validate::Workspace &m_ws;
    float m_outside;
};

struct Corner
{
    Eigen::Vector3f p, g;
    float v = 0.0f;
};

struct SurfacePoint
{
    Eigen::Vector3f p, n;
};

SurfacePoint crossing(const Corner &a, const Corner &b)
{
    const float t = a.v / (a.v - b.v); // a and b have opposite signs
    SurfacePoint s;
    s.p = a.p + t * (b.p - a.p);
    const Eigen::Vector3f g = a.g + t * (b.g - a.g);
    // The margin grows inwards: the outward normal is against its gradient.
    s.n = g.squaredNorm() > 0.0f ? Eigen::Vector3f(-g.normalized()) : Eigen::Vector3f::Zero();
    return s;
}

void emitTriangle(std::vector<float> &out, SurfacePoint a, SurfacePoint b, SurfacePoint c,
                  const Eigen::Vector3f &outward)
{
    Eigen::Vector3f n = (b.p - a.p).cross(c.p - a.p);
    if (n.squaredNorm() <= 0.0f)
        return;
    if (n.dot(outward) < 0.0f) {
        std::swap(b, c);
        n = -n;
    }
    n.normalize();
    for (const SurfacePoint *s : {&a, &b, &c}) {
        const Eigen::Vector3f normal = s->n.squaredNorm() > 0.0f ? s->n : n;
        out.insert(out.end(), {s->p.x(), s->p.y(), s->p.z(), normal.x(), normal.y(), normal.z()});
    }
}

void tetrahedron(std::vector<float> &out, const std::array<const Corner *, 4> &c)
{
    int inside[4], outside[4];
    int ni = 0, no = 0;
    for (int i = 0; i < 4; ++i) {
        if (c[i]->v >= 0.0f)
            inside[ni++] = i;
        else
            outside[no++] = i;
    }
    if (ni == 0 || no == 0)
        return;
    Eigen::Vector3f inC = Eigen::Vector3f::Zero(), outC = Eigen::Vector3f::Zero();
    for (int i = 0; i < ni; ++i)
        inC += c[inside[i]]->p / float(ni);
    for (int i = 0; i < no; ++i)
        outC += c[outside[i]]->p / float(no);
    const Eigen::Vector3f outward = outC - inC;
    if (ni == 1 || no == 1) {
        const bool loneInside = ni == 1;
        const Corner &lone = *c[loneInside ? inside[0] : outside[0]];
        const int *others = loneInside ? outside : inside;
        emitTriangle(out, crossing(lone, *c[others[0]]), crossing(lone, *c[others[1]]),
                     crossing(lone, *c[others[2]]), outward);
        return;
    }
    // Two in, two out: a quad through the four crossing edges, in cyclic order.
    const Corner &i0 = *c[inside[0]], &i1 = *c[inside[1]];
    const Corner &o0 = *c[outside[0]], &o1 = *c[outside[1]];
    const SurfacePoint a = crossing(i0, o0), b = crossing(i0, o1), d = crossing(i1, o1),
                       e = crossing(i1, o0);
    emitTriangle(out, a, b, d, outward);
    emitTriangle(out, a, d, e, outward);
}

void addContours(WorkspaceMesh &mesh, double spacing)
{
    mesh.contourSpacingMm = spacing;
    const float *v = mesh.surface.data();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t, v += 3 * kSurfaceFloatsPerVertex) {
        Eigen::Vector3f p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = Eigen::Vector3f(v[k * kSurfaceFloatsPerVertex],
                                   v[k * kSurfaceFloatsPerVertex + 1],
                                   v[k * kSurfaceFloatsPerVertex + 2]);
        const float lo = std::min({p[0].z(), p[1].z(), p[2].z()});
        const float hi = std::max({p[0].z(), p[1].z(), p[2].z()});
        for (double level = std::ceil(lo / spacing) * spacing; level < hi; level += spacing) {
            // Edges from below the level to at-or-above it cross it once (half-open, so a
            // vertex on the level is counted on one side only).
            const float z = float(level);
            Eigen::Vector3f ends[2];
            int n = 0;
            for (int e = 0; e < 3 && n < 2; ++e) {
                const Eigen::Vector3f &a = p[e], &b = p[(e + 1) % 3];
                if ((a.z() < z) != (b.z() < z)) {
                    const float s = (z - a.z()) / (b.z() - a.z());
                    ends[n++] = a + s * (b - a);
                }
            }
            if (n == 2)
                for (const Eigen::Vector3f &q : ends)
                    mesh.contours.insert(mesh.contours.end(), {q.x(), q.y(), q.z()});
        }
    }
}

} // namespace

WorkspaceMesh buildWorkspaceMesh(const validate::Workspace &ws, double contourSpacingMm)
{
    WorkspaceMesh mesh;
    if (ws.nx <= 0 || ws.ny <= 0 || ws.nz <= 0 || ws.reachableCount == 0
        || ws.margin.size() != std::size_t(ws.nx) * ws.ny * ws.nz)
        return mesh;
    const Field field(ws);
    // The cube's six tetrahedra around its diagonal 0-7 (corner bits: x = 1, y = 2, z = 4).
    static constexpr int kTets[6][4]
        = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
    for (int z = -1; z < ws.nz; ++z) {
        for (int y = -1; y < ws.ny; ++y) {
            for (int x = -1; x < ws.nx; ++x) {
                std::array<Corner, 8> corners;
                bool anyIn = false, anyOut = false;
                for (int k = 0; k < 8; ++k) {
                    const int cx = x + (k & 1), cy = y + ((k >> 1) & 1), cz = z + ((k >> 2) & 1);
                    corners[k].v = field.at(cx, cy, cz);
                    (corners[k].v >= 0.0f ? anyIn : anyOut) = true;
                }
                if (!anyIn || !anyOut)
                    continue;
                for (int k = 0; k < 8; ++k) {
                    const int cx = x + (k & 1), cy = y + ((k >> 1) & 1), cz = z + ((k >> 2) & 1);
                    corners[k].p = field.point(cx, cy, cz);
                    corners[k].g = field.gradient(cx, cy, cz);
                }
                for (const auto &t : kTets)
                    tetrahedron(mesh.surface,
                                {&corners[t[0]], &corners[t[1]], &corners[t[2]], &corners[t[3]]});
            }
        }
    }
    for (int z = 0; z < ws.nz; ++z) {
        for (int y = 0; y < ws.ny; ++y) {
            for (int x = 0; x < ws.nx; ++x) {
                if (field.at(x, y, z) < 0.0f)
                    continue;
                if (field.at(x - 1, y, z) < 0.0f || field.at(x + 1, y, z) < 0.0f
                    || field.at(x, y - 1, z) < 0.0f || field.at(x, y + 1, z) < 0.0f
                    || field.at(x, y, z - 1) < 0.0f || field.at(x, y, z + 1) < 0.0f) {
                    const Eigen::Vector3f p = field.point(x, y, z);
                    mesh.points.insert(mesh.points.end(), {p.x(), p.y(), p.z()});
                }
            }
        }
    }
    addContours(mesh, contourSpacingMm > 0.0 ? contourSpacingMm : std::max(10.0, 2.0 * ws.stepMm));
    return mesh;
}

validate::Workspace subsampledWorkspace(const validate::Workspace &ws, int stride)
{
    stride = std::max(1, stride);
    validate::Workspace out;
    out.origin = ws.origin;
    out.stepMm = ws.stepMm * stride;
    out.volumeMm3 = ws.volumeMm3;
    out.min = ws.min;
    out.max = ws.max;
    out.tooLarge = ws.tooLarge;
    if (ws.nx <= 0 || ws.ny <= 0 || ws.nz <= 0
        || ws.margin.size() != std::size_t(ws.nx) * ws.ny * ws.nz)
        return out;
    const auto coarse = [stride](int n) { return (n - 1 + stride - 1) / stride + 1; };
    out.nx = coarse(ws.nx);
    out.ny = coarse(ws.ny);
    out.nz = coarse(ws.nz);
    out.margin.assign(std::size_t(out.nx) * out.ny * out.nz,
                      std::numeric_limits<float>::quiet_NaN());
    for (int z = 0; z < out.nz; ++z) {
        const int fz = z * stride;
        for (int y = 0; y < out.ny; ++y) {
            const int fy = y * stride;
            for (int x = 0; x < out.nx; ++x) {
                const int fx = x * stride;
                if (fx >= ws.nx || fy >= ws.ny || fz >= ws.nz)
                    continue;
                const float m = ws.margin[ws.index(fx, fy, fz)];
                out.margin[out.index(x, y, z)] = m;
                if (m >= 0.0f)
                    ++out.reachableCount;
            }
        }
    }
    return out;
}

WorkspaceMesh buildWorkspaceMesh(const validate::Workspace &ws, double contourSpacingMm,
                                 std::size_t maxTriangles)
{
    double ratio = 0.0, spacing = 0.0;
    {
        WorkspaceMesh mesh = buildWorkspaceMesh(ws, contourSpacingMm);
        if (maxTriangles == 0 || mesh.triangleCount() <= maxTriangles)
            return mesh;
        ratio = double(mesh.triangleCount()) / double(maxTriangles);
        spacing = mesh.contourSpacingMm; // the full mesh's contours, for the same look
    }
    // The surface's triangles go with the square of the grid's resolution: start at the
    // stride that should fit, then coarsen until it does.
    int stride = std::max(2, int(std::ceil(std::sqrt(ratio))));
    const int largest = std::max({ws.nx, ws.ny, ws.nz, 2});
    for (;; ++stride) {
        const validate::Workspace coarse = subsampledWorkspace(ws, stride);
        WorkspaceMesh m = buildWorkspaceMesh(coarse, spacing);
        m.stride = stride;
        if (m.triangleCount() <= maxTriangles || stride >= largest)
            return m;
    }
}

} // namespace hexamill::ui
