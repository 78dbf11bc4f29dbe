# An office floor: a corridor with rooms on both sides, all walls straight (a polygonal world
# for PSR1/PSR2 and the ASF path). 24 m x 12 m; the corridor runs along x at y = 5..7.
name: office
walls:
  - {from: [0, 0], to: [24, 0]}
  - {from: [24, 0], to: [24, 12]}
  - {from: [24, 12], to: [0, 12]}
  - {from: [0, 12], to: [0, 0]}
  # Corridor walls with doors into the rooms.
  - {from: [0, 5], to: [24, 5], thickness: 0.15,
     doors: [{at: 3.0}, {at: 9.0}, {at: 15.0, open: false}, {at: 21.0}]}
  - {from: [0, 7], to: [24, 7], thickness: 0.15,
     doors: [{at: 4.5}, {at: 12.0}, {at: 19.5}]}
  # Partitions between rooms.
  - {from: [6, 0], to: [6, 5], thickness: 0.15}
  - {from: [12, 0], to: [12, 5], thickness: 0.15}
  - {from: [18, 0], to: [18, 5], thickness: 0.15}
  - {from: [8, 7], to: [8, 12], thickness: 0.15}
  - {from: [16, 7], to: [16, 12], thickness: 0.15}
boxes:
  # Desks and cabinets (rectangular, axis-aligned).
  - {center: [2.0, 1.0], size: [1.6, 0.8], height: 0.75}
  - {center: [9.0, 1.2], size: [1.6, 0.8], height: 0.75}
  - {center: [15.0, 4.2], size: [2.0, 0.6], height: 1.8}
  - {center: [21.0, 1.0], size: [1.2, 1.2], height: 0.75}
  - {center: [3.0, 11.0], size: [2.4, 0.8], height: 0.75}
  - {center: [12.0, 9.5], size: [1.0, 2.0], height: 0.75}
  - {center: [20.0, 11.4], size: [3.0, 0.6], height: 1.8}
