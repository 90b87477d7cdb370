# An empty GUI test: paraview runs gui_smoke.py (its --script option) at startup, plays this test
# (nothing) and exits (its --exit option).
