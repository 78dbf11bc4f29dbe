net: small
categories:
  - {id: s, label: switch}
  - {id: a, label: action}
places:
  - {id: S0, category: s, tokens: 1}
  - {id: S1, category: s}
  - {id: A0, category: a, tokens: 1}
  - {id: A1, category: a}
transitions:
  - {id: on, paper: t1, event: go, in: {S0: 1}, out: {S1: 1}}
  - {id: act, label: follow, in: {A0: 1}, out: {A1: 1}, read: {S1: 2}}
