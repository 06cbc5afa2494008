"""run/gallery_page.py on two hand-made champions: the audit table's
figures are the audit's distances in body lengths per second, a failed check
fails the champion, and the materials are counted per spring.

usage: gallery_page_test.py SOURCE_DIR
"""
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(sys.argv.pop(1) if len(sys.argv) > 1 else ".")
HEADER = "check,what,valid,fitness,spread_lo,spread_hi,change,relative,holds,verdict\n"


def scene(positions, springs, dt=0.0004):
    """A champion scene: 3.5 s with a 0.5 s settle, so 3 s are measured."""
    text = f"[simulation]\ndt = {dt}\nduration = 3.5\nomega = 6.283185307179586\nbreathing_ramp = 0.5\n"
    for p in positions:
        text += f"\n[[mass]]\nposition = {list(p)}\nmass = 0.1\n"
    for (a, b), (k, bb, c) in springs:
        text += f"\n[[spring]]\nends = [{a}, {b}]\nk = {k}\nrest = 0.1\nb = {bb}\nc = {c}\n"
    return text


def audit(baseline, changes, holds):
    """An audit CSV: the baseline distance [m] and each check's relative change."""
    rows = [f"baseline,the robot as given,yes,{baseline},{baseline},{baseline},0,0,,\n"]
    for check, relative in changes.items():
        d = baseline * (1 + relative)
        rows.append(f"{check},x,yes,{d},{d},{d},{d - baseline},{relative},{holds[check]},x\n")
    return HEADER + "".join(rows)


class GalleryPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = Path(cls.tmp.name)
        champions, out = root / "champions", root / "docs" / "img"
        champions.mkdir()
        out.mkdir(parents=True)
        # a 0.3 m x 0.1 m body: 60 springs of one material, 40 of another, 1 mixed
        bar = [(0, 0, 0), (0.3, 0, 0), (0, 0.1, 0), (0.3, 0.1, 0)]
        springs = [((0, 1), (20000.0, 0.0, 0.0))] * 60 + [((2, 3), (5000.0, 0.25, 3.14))] * 40
        springs.append(((0, 3), (12500.0, 0.125, 1.57)))
        (champions / "bar.toml").write_text(scene(bar, springs))
        (champions / "bar.txt").write_text("Bar\nA bar.\necho evolve bar\n")
        checks = {"dt/4": -0.03, "verlet": 0.01, "spring noise": -0.02, "normal=reaction": 0.0}
        (out / "bar.audit.csv").write_text(audit(0.9, checks, dict.fromkeys(checks, "yes")))
        # a 0.1 m cube whose springs all differ, failing its Verlet check
        cube = [(0, 0, 0), (0.1, 0, 0), (0, 0.1, 0), (0, 0, 0.1)]
        springs = [((0, i % 3 + 1), (1000.0 + i, 0.1, 0.5)) for i in range(6)]
        (champions / "cube.toml").write_text(scene(cube, springs, dt=0.0001))
        (champions / "cube.txt").write_text("Cube\nA cube.\necho evolve cube\n")
        holds = dict.fromkeys(checks, "yes") | {"verlet": "no"}
        (out / "cube.audit.csv").write_text(audit(0.6, checks | {"verlet": -0.2}, holds))
        cls.page = subprocess.run(
            ["/usr/bin/python3", str(SOURCE / "run" / "gallery_page.py"), str(champions), str(out),
             "--root", str(root)], check=True, capture_output=True, text=True).stdout

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def row(self, title):
        return next(line for line in self.page.splitlines() if line.startswith(f"| {title} |"))

    def test_audit_rows_are_in_body_lengths_per_second(self):
        # 0.9 m over 3 s on a 0.3 m body is 1 bl/s; 3% less at dt / 4
        self.assertEqual(self.row("Bar"), "| Bar | 1.000 | 0.970 (-3.0%) | 1.010 (+1.0%) | 0.980 (-2.0%) "
                                          "| 1.000 (+0.0%) | passes |")
        # 0.6 m over 3 s on a 0.1 m cube is 2 bl/s
        self.assertTrue(self.row("Cube").startswith("| Cube | 2.000 | "))

    def test_a_failed_check_fails_the_champion(self):
        self.assertTrue(self.row("Cube").endswith("| 1.600 (-20.0%) | 1.960 (-2.0%) | 2.000 (+0.0%) | fails |"))

    def test_materials_are_counted_per_spring(self):
        self.assertIn("| 20000 | 0.000 | 0.000 | 60 |", self.page)
        self.assertIn("| 5000 | 0.250 | 3.140 | 40 |", self.page)
        self.assertIn("| 1 other | | | 1 |", self.page)

    def test_distinct_springs_are_given_as_ranges(self):
        self.assertIn("Materials: every spring its own: k 1000 to 1005 N/m", self.page)

    def test_each_champion_has_its_picture_and_commands(self):
        self.assertIn("![bar](img/bar.gif)", self.page)
        self.assertIn("A cube.", self.page)
        self.assertIn("echo evolve cube", self.page)


if __name__ == "__main__":
    unittest.main()
