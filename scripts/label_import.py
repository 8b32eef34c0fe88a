"""Add a real screenshot to the development set from a git repository on this machine.

    python scripts/label_import.py --git-dir CLONE/.git --path fastlane/.../1.png --id markor-files \\
        --app Markor --repo gsantner/markor --licence Apache-2.0 --holder "Gregor Santner" \\
        --licence-file LICENSE.txt --platform android --theme light

The picture is read at the given commit (HEAD by default), scaled down to at most 1080 px wide
and written as data/real_screens/images/<id>.png (or .jpg, quality 90, where the PNG would pass
400 KB); its source is recorded in sources.json and SOURCES.md, and the repository's licence
text copied to licences/. Then draft its labels with scripts/label_draft.py.
"""

from __future__ import annotations

import argparse
import io
import subprocess
import sys
from pathlib import Path

from PIL import Image

from periguru.evaluation.real_screens import DEFAULT_ROOT, Source, read_sources, write_sources

MAX_WIDTH = 1080
MAX_PNG_BYTES = 400_000


def git(git_dir: str, *args: str) -> bytes:
    return subprocess.run(["git", "--git-dir", git_dir, *args], check=True, capture_output=True).stdout


def encoded(image: Image.Image) -> tuple[bytes, str]:
    """PNG where it stays small, else JPEG quality 90."""
    image = image.convert("RGB")
    if image.width > MAX_WIDTH:
        image = image.resize((MAX_WIDTH, round(image.height * MAX_WIDTH / image.width)), Image.LANCZOS)
    png = io.BytesIO()
    image.save(png, "PNG", optimize=True)
    if png.tell() <= MAX_PNG_BYTES:
        return png.getvalue(), "png"
    jpeg = io.BytesIO()
    image.save(jpeg, "JPEG", quality=90)
    return jpeg.getvalue(), "jpg"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--git-dir", required=True)
    parser.add_argument("--commit", default="HEAD")
    parser.add_argument("--path", required=True, help="the picture's path in the repository")
    parser.add_argument("--id", required=True, help="the screen's name in the set, e.g. markor-files")
    parser.add_argument("--app", required=True)
    parser.add_argument("--repo", required=True, help="owner/name")
    parser.add_argument("--licence", required=True, help="SPDX id: MIT, Apache-2.0, BSD-3-Clause ...")
    parser.add_argument("--holder", required=True, help="the copyright holder the licence names")
    parser.add_argument("--licence-file", default="LICENSE", help="the licence's path in the repository")
    parser.add_argument("--platform", choices=("android", "ios"), required=True)
    parser.add_argument("--theme", choices=("light", "dark"), required=True)
    parser.add_argument("--root", type=Path, default=DEFAULT_ROOT)
    args = parser.parse_args(argv)

    commit = git(args.git_dir, "rev-parse", args.commit).decode().strip()
    data, ext = encoded(Image.open(io.BytesIO(git(args.git_dir, "show", f"{commit}:{args.path}"))))
    for old in (args.root / "images").glob(f"{args.id}.*"):
        old.unlink()
    (args.root / "images").mkdir(parents=True, exist_ok=True)
    (args.root / "images" / f"{args.id}.{ext}").write_bytes(data)
    licences = args.root / "licences"
    licences.mkdir(parents=True, exist_ok=True)
    licence_name = args.repo.replace("/", "+") + ".txt"
    (licences / licence_name).write_bytes(git(args.git_dir, "show", f"{commit}:{args.licence_file}"))
    sources = [s for s in read_sources(args.root) if s.id != args.id]
    sources.append(
        Source(
            id=args.id,
            image=f"images/{args.id}.{ext}",
            app=args.app,
            platform=args.platform,
            theme=args.theme,
            repo=args.repo,
            commit=commit,
            path=args.path,
            licence=args.licence,
            holder=args.holder,
            licence_file=f"licences/{licence_name}",
        )
    )
    write_sources(args.root, sorted(sources, key=lambda s: s.id))
    print(f"{args.id}: images/{args.id}.{ext} ({len(data) // 1024} KB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
