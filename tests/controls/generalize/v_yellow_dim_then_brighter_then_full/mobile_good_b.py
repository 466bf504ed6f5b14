def v_yellow_dim_then_brighter_then_full():
    """Three levels in a loop, each switched off on its own timer, with a short dark gap between."""
    for level in [0.15, 0.5, 1.0]:
        set_light(color="yellow", brightness=level, duration=1.2)
        wait(seconds=1.4)
