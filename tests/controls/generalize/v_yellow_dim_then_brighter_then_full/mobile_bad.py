def v_yellow_dim_then_brighter_then_full():
    """Steps the levels the wrong way round: full, then half, then dim."""
    set_light(color="yellow", brightness=1.0)
    wait(seconds=1.0)
    set_light(color="yellow", brightness=0.6)
    wait(seconds=1.0)
    set_light(color="yellow", brightness=0.25)
    wait(seconds=1.0)
    lights_off()
