"""Reading the field canvas in the browser tests: the colour drawn at a point of the field."""


def pixel(page, x: float, y: float) -> tuple[int, int, int]:
    """The field canvas's colour at a point of the field (mm)."""
    return tuple(page.evaluate("""([x, y]) => {
        const [u, v] = viewer.toPixel(x, y);
        const d = document.getElementById('field').getContext('2d')
            .getImageData(Math.floor(u), Math.floor(v), 1, 1).data;
        return [d[0], d[1], d[2]]; }""", [x, y]))


def close(color, expected, tolerance=12) -> bool:
    return all(abs(a - b) <= tolerance for a, b in zip(color, expected, strict=True))
