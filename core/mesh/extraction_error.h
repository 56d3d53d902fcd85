#pragma once
#include "field/field.h"
#include "mesh/isosurface.h"
#include "mesh/triangle_mesh.h"

namespace mv {

// The error model of the extraction: how far the volume of the mesh may be from that of {F > 0}.
//
// The leading term. Two effects, both O(h^2) per unit area for a cell edge h:
// - chords: a flat triangle cuts across the curved surface. If the surface over a triangle is the quadric
//   with second fundamental form II, the mean height of the triangle above it is -(1/24) sum_edges II(e, e),
//   and II(e, e) = (n_b - n_a) . (b - a) for the edge e = b - a with the exact unit outward normals n at its
//   ends (n = -grad F / |grad F|). For a sphere of radius r this is -(1/24) sum |e|^2 / r.
// - corners: Flying Edges puts a corner where the linear interpolation of F along a grid edge vanishes, not
//   where F does. F(p) / |grad F(p)| is, to first order, how far inside the liquid corner p lies.
// Per triangle t of area A_t the volume error is A_t times the mean height of the triangle over the surface;
// signedEstimate S sums that: V(mesh) - V({F > 0}) = S + o(h^2).
//
// The rest. The corrected volume C_h = V(mesh_h) - S_h converges faster than h^2. Its change from the mesh of
// the same bounds at cell edge 2h bounds what S misses at h, |C_h - V| <= |C_h - C_2h|, as long as that error
// shrinks at least linearly (true once the coarse grid resolves the surface's features). So
//   expected = |S_h| + |C_h - C_2h|   >=   |V(mesh_h) - V({F > 0})|.
struct ExtractionError {
    double area = 0;            // the mesh's surface area
    double signedEstimate = 0;  // S: estimated V(mesh) - V({F > 0}) (leading term)
    double chord = 0;           // the chord part of S
    double corner = 0;          // the corner part of S
    double chordMagnitude = 0;  // sum over triangles of |chord part|
    double cornerMagnitude = 0; // sum over triangles of |corner part|
    double correctedVolume = 0; // C_h = V(mesh) - S (filled by extractionError)
    double residual = 0;        // |C_h - C_2h| (filled by extractionError)
    double expected = 0;        // |S| + residual (filled by extractionError)
};

// The leading term only: evaluates F and grad F at every point of the mesh (in parallel; the sums run in
// triangle order, so the result does not depend on the thread count).
ExtractionError leadingExtractionError(const Field& field, const TriangleMesh& mesh);

// The whole model for a surface whose volume is meshVolume: the leading term on it, and the same on a second
// extraction of the same bounds at twice the cell edge (about 1/8 of the sampling work).
ExtractionError extractionError(const Field& field, const Isosurface& surface, double meshVolume);

} // namespace mv
