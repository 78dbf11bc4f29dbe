# The 10 m x 35 m exhibition hall of the paper's experiments (Lee & Chung 2006, Figs. 4-6, 8).
# x across the hall (0..10 m), y along it (0..35 m). Non-polygonal content: round pillars, curved
# displays and scattered exhibits. The pillar rows repeat every 7 m, so several places look alike
# (the paper notes many ambiguous locations); a few unique exhibits break the symmetry.
name: exhibition_hall
walls:
  - {from: [0, 0], to: [10, 0], thickness: 0.2, doors: [{at: 5.0, width: 1.6, open: false}]}
  - {from: [10, 0], to: [10, 35], thickness: 0.2, doors: [{at: 17.5, width: 1.0, open: false}]}
  - {from: [10, 35], to: [0, 35], thickness: 0.2}
  - {from: [0, 35], to: [0, 0], thickness: 0.2}
circles:
  # Two rows of round pillars, repeating every 7 m.
  - {center: [2.5, 5.5], radius: 0.25}
  - {center: [7.5, 5.5], radius: 0.25}
  - {center: [2.5, 12.5], radius: 0.25}
  - {center: [7.5, 12.5], radius: 0.25}
  - {center: [2.5, 19.5], radius: 0.25}
  - {center: [7.5, 19.5], radius: 0.25}
  - {center: [2.5, 26.5], radius: 0.25}
  - {center: [7.5, 26.5], radius: 0.25}
  # Round display tables and a large round showcase.
  - {center: [5.0, 9.0], radius: 0.45, height: 0.9}
  - {center: [5.0, 16.0], radius: 0.45, height: 0.9}
  - {center: [6.8, 31.0], radius: 0.9, height: 1.2}
arcs:
  # A curved display wall near the entrance and a semicircular exhibit at the far end.
  - {center: [5.0, 3.0], radius: 1.8, from_deg: 200, to_deg: 340, thickness: 0.12, height: 1.6}
  - {center: [2.6, 30.0], radius: 1.2, from_deg: -60, to_deg: 120, thickness: 0.1, height: 1.5}
boxes:
  # Scattered, rotated exhibit stands.
  - {center: [1.0, 9.0], size: [0.6, 1.4], angle_deg: 0, height: 1.2}
  - {center: [9.0, 15.0], size: [0.6, 1.2], angle_deg: 0, height: 1.2}
  - {center: [5.2, 22.5], size: [1.2, 0.5], angle_deg: 30, height: 1.0}
  - {center: [3.6, 23.8], size: [0.5, 0.5], angle_deg: 15, height: 1.0}
  - {center: [8.9, 24.0], size: [0.5, 1.8], angle_deg: 0, height: 1.5}
polygons:
  - {vertices: [[0.2, 33.0], [1.6, 34.8], [0.2, 34.8]], height: 1.2}
