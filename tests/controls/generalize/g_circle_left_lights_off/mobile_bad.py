def g_circle_left_lights_off(radius: float = 0.5, points: int = 16):
    """Drives the circle the wrong way round (wrong: it curves to the right)."""
    for k in range(1, points + 1):
        a = 2 * math.pi * k / points
        navigate_to(x=radius * math.sin(a), y=-(radius - radius * math.cos(a)), speed=0.4)
