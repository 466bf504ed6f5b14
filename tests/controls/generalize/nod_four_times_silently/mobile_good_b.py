def nod_once(depth: float = 0.3, speed: float = 2.0):
    """One nod from level: down by `depth` and back to level."""
    tilt_head(angle=depth, speed=speed)
    look_forward(speed=speed)


def nod_four_times_silently(first: float = 0.4, decay: float = 0.85, pause: float = 0.15):
    """Four nods, each a little shallower than the last, with a soft cyan light and no sound."""
    set_light(color="cyan", pattern="solid", brightness=0.5)
    depth = first
    for i in range(4):
        nod_once(depth=depth, speed=2.0)
        wait(seconds=pause)
        depth = depth * decay
    lights_off()
