"""One-command evaluation of grasp policies: `python -m aograsp_drake.eval sim|realworld`.

- `sim`: the paper's simulation protocol on the held-out clouds of a generated dataset
  (val = held-out train-category instances, test = the test categories): the top-1 proposal of
  each cloud executed with the floating-gripper protocol.
- `realworld`: the 120-scene real-world-style suite (`scenarios/realworld/`) with the full
  arm: perceive, plan, grasp, 3 s compliant actuation.
Modules: `policies` (what is evaluated), `jobs` (the resumable job store and dispatch),
`sim` / `realworld` (the protocols' jobs), `report` (tables, intervals, plots; no pydrake).
"""
