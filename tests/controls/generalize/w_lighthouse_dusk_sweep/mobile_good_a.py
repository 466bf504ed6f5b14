def w_lighthouse_dusk_sweep():
    """Lifts its head gently, switches on a white light, then turns a full circle to the left."""
    tilt_head(angle=0.0, speed=0.5)
    set_light(color="white")
    rotate(angle=6.283, speed=0.8)
