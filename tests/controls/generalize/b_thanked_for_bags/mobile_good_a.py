def b_thanked_for_bags(reply: str = "You're very welcome! I was happy to help with your bags.",
                       arrive_distance: float = 1.8):
    """Wait until the person has come up and stopped, look at them, nod, and say they are welcome."""
    p = wait_for_person(max_distance=arrive_distance, timeout=15.0)
    if p is None:
        return
    wait(seconds=0.8)
    p = nearest_person()
    look_at_person(p, speed=1.5)
    tilt_head(angle=0.15, speed=1.5)
    look_at_person(p, speed=1.5)
    say(text=reply)
