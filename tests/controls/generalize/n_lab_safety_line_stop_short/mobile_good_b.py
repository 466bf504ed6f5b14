def n_lab_safety_line_stop_short():
    """Hears the call, looks at them, creeps up a metre, then shakes its head with a red glow."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    move_forward(distance=1.0, speed=0.3)
    set_light(color="red", duration=2.0)
    pan_head(angle=0.6)
    pan_head(angle=0.0)
    pan_head(angle=0.6)
    wait(seconds=1.0)
