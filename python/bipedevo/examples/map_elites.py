#!/usr/bin/python3
"""MAP-Elites through bipedevo's evaluation service, in a few dozen lines: the same algorithm as
bipedevo-master --algorithm map-elites, drawing from the same random engine (mt19937_64, with the
master's uniform draws written out), so that for the same seed and settings it builds the same
archive, cell for cell and gene for gene.

    /usr/bin/python3 python/bipedevo/examples/map_elites.py --connect tcp://127.0.0.1:5557 --seed 1 \\
        --descriptors phase_lag,step_frequency --ranges 0:360,0:10 --cells 20 --initial 1000 --batch 200 --batches 50

--compare RUN/archive.json checks the archive against a master's run of the same settings.
"""
import argparse
import json
import math
import sys

from bipedevo import controllers
from bipedevo.client import Client

M64 = (1 << 64) - 1


class Random:
    """The master's Random (master/random.h): std::mt19937_64 and its draws."""

    def __init__(self, seed):
        self.mt = [seed & M64] + [0] * 311
        for i in range(1, 312):
            self.mt[i] = (6364136223846793005 * (self.mt[i - 1] ^ (self.mt[i - 1] >> 62)) + i) & M64
        self.index = 312

    def next(self):
        if self.index == 312:
            for i in range(312):
                x = (self.mt[i] & 0xFFFFFFFF80000000) | (self.mt[(i + 1) % 312] & 0x7FFFFFFF)
                self.mt[i] = self.mt[(i + 156) % 312] ^ (x >> 1) ^ (0xB5026F5AA96619E9 if x & 1 else 0)
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        return (y ^ (y >> 43)) & M64

    def uniform01(self):
        return (self.next() >> 11) * 2.0 ** -53

    def below(self, n):
        limit = M64 - M64 % n
        while (x := self.next()) >= limit:
            pass
        return x % n

    def gene(self):
        return (self.below(201) - 100) / 100.0


def cell_of(descriptors, names, ranges, cells):
    """The master's GridArchive::cell_of: each value clipped into its range; None if one is undefined."""
    cell = 0
    for name, (low, high) in zip(names, ranges):
        value = descriptors[name]
        if value is None:
            return None
        index = min(max(math.floor((value - low) / (high - low) * cells), 0), cells - 1)
        cell = cell * cells + index
    return cell


def map_elites(client, seed, names, ranges, cells, initial, batch, batches, mutations=7.0, controller="decoupled",
               steps=2000, **model):
    """{cell: (fitness, genes)} after the initial batch and BATCHES more, as the master builds it."""
    random, archive, length = Random(seed), {}, controllers.genes(controller)
    for b in range(batches + 1):
        if b == 0 or not archive:
            genomes = [[random.gene() for _ in range(length)] for _ in range(initial if b == 0 else batch)]
        else:
            parents = [archive[c][1] for c in sorted(archive)]
            genomes = []
            for _ in range(batch):
                child = list(parents[random.below(len(parents))])
                p = mutations / len(child)
                for i in range(len(child)):
                    if random.uniform01() < p:
                        child[i] = random.gene()
                genomes.append(child)
        for genes, r in zip(genomes, client.evaluate_results(genomes, controller, steps, descriptors=True, **model)):
            cell = cell_of(r.descriptors, names, ranges, cells)
            if cell is not None and (cell not in archive or r.fitness > archive[cell][0]):
                archive[cell] = (r.fitness, genes)
    return archive


def differences(archive, master_archive):
    """What differs between our archive and a master's archive.json (empty: the same)."""
    theirs = {e["cell"]: (e["fitness"], e["genes"]) for e in master_archive["elites"]}
    return [f"cell {c}: {archive.get(c, (None,))[0]} here, {theirs.get(c, (None,))[0]} in the master's"
            for c in sorted(set(archive) | set(theirs)) if archive.get(c) != theirs.get(c)]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--connect", default="tcp://127.0.0.1:5557")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--descriptors", default="phase_lag,step_frequency")
    parser.add_argument("--ranges", default="0:360,0:10", help="MIN:MAX per descriptor")
    parser.add_argument("--cells", type=int, default=20)
    parser.add_argument("--initial", type=int, default=1000)
    parser.add_argument("--batch", type=int, default=200)
    parser.add_argument("--batches", type=int, default=50)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--compare", help="a master's archive.json of the same settings")
    args = parser.parse_args()
    names = args.descriptors.split(",")
    ranges = [tuple(float(v) for v in r.split(":")) for r in args.ranges.split(",")]
    if len(ranges) != len(names) or any(len(r) != 2 or r[0] >= r[1] for r in ranges):
        parser.error(f"--ranges {args.ranges!r}: one MIN:MAX with MIN < MAX per descriptor ({args.descriptors})")
    with Client(args.connect) as client:
        archive = map_elites(client, args.seed, names, ranges, args.cells, args.initial, args.batch, args.batches,
                             steps=args.steps)
    print(f"{len(archive)} elites of {args.cells ** len(names)} cells; best "
          f"{max((f for f, _ in archive.values()), default=float('nan')):.3f}")
    if args.compare:
        with open(args.compare) as f:
            diff = differences(archive, json.load(f))
        print("the same archive as the master's" if not diff else "\n".join(["differs from the master's:"] + diff))
        return 1 if diff else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
