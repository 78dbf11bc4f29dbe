# The localization Petri net of Lee & Chung (2006), Fig. 3 / Table II, as reconstructed in
# core/petri/README.md ("The localization net"). A plain P/T net: every arc is an input, output or
# read (self-loop) arc with a positive weight; no inhibitor arcs. Seven categories, one token each.
# Transition ids name the paper's transition, the source place and, where the paper's condition
# is a disjunction, the place that satisfies it (t16_from_P15_with_P10). See core/petri/README.md.
# Internal transitions are tried in the order listed: set 5, then set 7, then set 6.
net: dsloc_localization
categories:
  - {id: set1, label: environment geometry}
  - {id: set2, label: environment dynamics}
  - {id: set3, label: sample distribution}
  - {id: set4, label: estimate reliability}
  - {id: set5, label: sensor update}
  - {id: set6, label: behaviour}
  - {id: set7, label: robot position}
# Initial marking: Fig. 6(a)/Fig. 7, position unknown {P2,P3,P6,P8,P10,P13,P17}.
places:
  - {id: P1, label: polygonal, category: set1}
  - {id: P2, label: non-polygonal, category: set1, tokens: 1}
  - {id: P3, label: static, category: set2, tokens: 1}
  - {id: P4, label: dynamic, category: set2}
  - {id: P5, label: local tracking, category: set3}
  - {id: P6, label: global positioning, category: set3, tokens: 1}
  - {id: P7, label: reliable, category: set4}
  - {id: P8, label: not reliable, category: set4, tokens: 1}
  - {id: P9, label: RISF+ASF update, category: set5}
  - {id: P10, label: RISF update, category: set5, tokens: 1}
  - {id: P11, label: skip update (prediction only), category: set5}
  - {id: P12, label: planned path tracking, category: set6}
  - {id: P13, label: random motion, category: set6, tokens: 1}
  - {id: P14, label: position known by initial setting, category: set7}
  - {id: P15, label: position from odometry, category: set7}
  - {id: P16, label: position from localizer, category: set7}
  - {id: P17, label: position unknown, category: set7, tokens: 1}
transitions:
  # Situation events (external), fired by the status estimator after each LRF update.
  - {id: t1, paper: t1, event: Poly, in: {P2: 1}, out: {P1: 1}}
  - {id: t2, paper: t2, event: Npoly, in: {P1: 1}, out: {P2: 1}}
  - {id: t3, paper: t3, event: SE, in: {P4: 1}, out: {P3: 1}}
  - {id: t4, paper: t4, event: DE, in: {P3: 1}, out: {P4: 1}}
  - {id: t5, paper: t5, event: Loc, in: {P6: 1}, out: {P5: 1}}
  - {id: t6, paper: t6, event: Glo, in: {P5: 1}, out: {P6: 1}}
  - {id: t7, paper: t7, event: Rel, in: {P8: 1}, out: {P7: 1}}
  - {id: t8, paper: t8, event: Nrel, in: {P7: 1}, out: {P8: 1}}
  # t14: an initial pose is given (external event InitialPose), from any other set-7 place.
  - {id: t14_from_P15, paper: t14, event: InitialPose, in: {P15: 1}, out: {P14: 1}}
  - {id: t14_from_P16, paper: t14, event: InitialPose, in: {P16: 1}, out: {P14: 1}}
  - {id: t14_from_P17, paper: t14, event: InitialPose, in: {P17: 1}, out: {P14: 1}}
  # Set 5, sensor update. t9: P1 and P3 -> P9; t10: P2 and P3 -> P10; t11: P4 -> P11.
  - {id: t9_from_P10, paper: t9, in: {P10: 1}, out: {P9: 1}, read: {P1: 1, P3: 1}}
  - {id: t9_from_P11, paper: t9, in: {P11: 1}, out: {P9: 1}, read: {P1: 1, P3: 1}}
  - {id: t10_from_P9, paper: t10, in: {P9: 1}, out: {P10: 1}, read: {P2: 1, P3: 1}}
  - {id: t10_from_P11, paper: t10, in: {P11: 1}, out: {P10: 1}, read: {P2: 1, P3: 1}}
  - {id: t11_from_P9, paper: t11, in: {P9: 1}, out: {P11: 1}, read: {P4: 1}}
  - {id: t11_from_P10, paper: t11, in: {P10: 1}, out: {P11: 1}, read: {P4: 1}}
  # Set 7, robot position. t16: P5 and P7 and not P11 (= P9 or P10) -> P16.
  - {id: t16_from_P14_with_P9, paper: t16, in: {P14: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P9: 1}}
  - {id: t16_from_P14_with_P10, paper: t16, in: {P14: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P10: 1}}
  - {id: t16_from_P15_with_P9, paper: t16, in: {P15: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P9: 1}}
  - {id: t16_from_P15_with_P10, paper: t16, in: {P15: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P10: 1}}
  - {id: t16_from_P17_with_P9, paper: t16, in: {P17: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P9: 1}}
  - {id: t16_from_P17_with_P10, paper: t16, in: {P17: 1}, out: {P16: 1}, read: {P5: 1, P7: 1, P10: 1}}
  # t15: P5, position was known (P14 or P16) and (P8 or P11) -> P15 (dead reckoning).
  - {id: t15_from_P14_with_P8, paper: t15, in: {P14: 1}, out: {P15: 1}, read: {P5: 1, P8: 1}}
  - {id: t15_from_P14_with_P11, paper: t15, in: {P14: 1}, out: {P15: 1}, read: {P5: 1, P11: 1}}
  - {id: t15_from_P16_with_P8, paper: t15, in: {P16: 1}, out: {P15: 1}, read: {P5: 1, P8: 1}}
  - {id: t15_from_P16_with_P11, paper: t15, in: {P16: 1}, out: {P15: 1}, read: {P5: 1, P11: 1}}
  # t17: P6 -> P17 (samples spread: the position is unknown).
  - {id: t17_from_P14, paper: t17, in: {P14: 1}, out: {P17: 1}, read: {P6: 1}}
  - {id: t17_from_P15, paper: t17, in: {P15: 1}, out: {P17: 1}, read: {P6: 1}}
  - {id: t17_from_P16, paper: t17, in: {P16: 1}, out: {P17: 1}, read: {P6: 1}}
  # Set 6, behaviour. t12: P5 and one of P14/P15/P16 -> P12; t13: P6 or P17 -> P13.
  - {id: t12_from_P13_with_P14, paper: t12, in: {P13: 1}, out: {P12: 1}, read: {P5: 1, P14: 1}}
  - {id: t12_from_P13_with_P15, paper: t12, in: {P13: 1}, out: {P12: 1}, read: {P5: 1, P15: 1}}
  - {id: t12_from_P13_with_P16, paper: t12, in: {P13: 1}, out: {P12: 1}, read: {P5: 1, P16: 1}}
  - {id: t13_from_P12_with_P6, paper: t13, in: {P12: 1}, out: {P13: 1}, read: {P6: 1}}
  - {id: t13_from_P12_with_P17, paper: t13, in: {P12: 1}, out: {P13: 1}, read: {P17: 1}}
