def q_called_over_mid_delivery_ask_to_wait():
    """When called, looks at them, nods, and shows a yellow pulse while it stays where it is."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.3, speed=1.5)
    look_at_person(person=p)
    set_light(color="yellow", pattern="pulse", duration=4.0)
    wait(seconds=4.0)
