def shiver(seconds: float = 1.5):
    """Shiver: tremble with cold or fear (a fast, tiny side-to-side quiver of the head).

    seconds: 0.5..5.0 s
    """
    for i in range(max(1, int(round(seconds / 0.2)))):
        pan_head(angle=0.08, speed=2.0)
        pan_head(angle=-0.08, speed=2.0)
    pan_head(angle=0.0, speed=2.0)
