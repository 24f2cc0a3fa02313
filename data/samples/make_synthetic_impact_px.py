#!/usr/bin/env python3
"""Regenerates synthetic-impact-px.txt: a SYNTHETIC fragment-mass list, not a measurement.

Pixel masses of one impacted egg shell as a 600-dpi scan would give them, drawn from the
scaling form of Wittel et al. (PRE 71, 016108): F(m) ~ m^-tau exp(-m/m0), tau = 1.35, m0 =
2e4 px, on [1 px, 5e5 px]; masses are whole pixels; pieces under 10 px are the dust phase:
counted in total_mass, left out of the list. Only the Python standard library; seeded.
"""
import math
import os
import random

# COUNT pieces in all, dust pieces included.
TAU, M0, LOW, HIGH, DUST, COUNT, SEED = 1.35, 2.0e4, 1.0, 5.0e5, 10, 4000, 20050116

rng = random.Random(SEED)
masses, dust_pieces, dust_pixels = [], 0, 0
while len(masses) + dust_pieces < COUNT:
    # Inverse transform of the bounded power law, then rejection for the exponential cut-off.
    u = rng.random()
    a = 1.0 - TAU
    m = (LOW**a + u * (HIGH**a - LOW**a)) ** (1.0 / a)
    if rng.random() > math.exp(-m / M0):
        continue
    px = max(1, int(m))
    if px < DUST:
        dust_pieces += 1
        dust_pixels += px
    else:
        masses.append(px)

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "synthetic-impact-px.txt"), "w") as out:
    out.write("# shellfrag mass sample\n")
    out.write("# unit: px\n")
    out.write(f"# total_mass: {sum(masses) + dust_pixels}\n")
    out.write(f"# resolution_limit: {DUST}\n")
    out.write("# provenance.origin: synthetic (data/samples/make_synthetic_impact_px.py), not a measurement\n")
    out.write(f"# provenance.model: m^-{TAU} exp(-m/{M0:g}) on [{LOW:g}, {HIGH:g}] px, seed {SEED}\n")
    out.write(f"# provenance.dust: {dust_pieces} pieces under the {DUST} px cut-off, {dust_pixels} px, counted in total_mass only\n")
    for m in masses:
        out.write(f"{m}\n")
