#pragma once
// How far from the origin anything in a track may be (m), checked wherever coordinates are read:
// spec points, centerline CSVs, imported meshes, terrain.
//
// Why 50 km: Bullet here is single precision, and a float near 50 000 m steps by 2^-8 m ≈ 4 mm,
// about the size of a contact's penetration slop; farther out contacts and wheel rays jitter.
// The longest circuits raced (the Nürburgring's Nordschleife, 20.8 km; Le Mans, 13.6 km) fit in
// a box a few kilometres across. It also bounds the loops that scale with a track's extent (the
// ground plane's grid, the city's blocks, the terrain) to finite, sane work.

namespace redline {

inline constexpr double kWorldHalfExtentM = 50000.0;
/// The same, for "expected ..." in messages.
inline constexpr const char* kWorldBoundsText = "within 50000 m of the origin";

}  // namespace redline
