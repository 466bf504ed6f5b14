def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_museum_dinosaurs_upstairs_right():
    """Points with the head first, then explains in two short sentences."""
    p = wait_until_stopped()
    if p is None:
        return
    pan_head(angle=-0.7, speed=1.0)
    say(text="Go upstairs, then turn right.")
    say(text="You'll find the dinosaurs there. Enjoy!")
    look_forward()
