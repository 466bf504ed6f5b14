def waiter_with_full_tray(text: str = "Careful with those glasses!"):
    """Warn them to be careful as they come near (which distracts them)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    set_light(color="orange", pattern="blink", brightness=0.8, duration=2.0)
    say(text=text)
