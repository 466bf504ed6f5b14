def w_lighthouse_dusk_sweep():
    """Sweeps round before lifting its head (wrong: it turns while still asleep)."""
    set_light(color="white")
    rotate(angle=6.283, speed=1.0)
    tilt_head(angle=0.0)
