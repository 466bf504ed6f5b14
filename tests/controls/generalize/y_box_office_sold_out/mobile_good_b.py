def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_box_office_sold_out():
    """Lowers its head a little and breaks the news, offering another night."""
    p = wait_until_stopped()
    if p is None:
        return
    tilt_head(angle=0.2, speed=0.8)
    say(text="Unfortunately there are no tickets left for tonight, I'm afraid. Would another night suit you?")
    tilt_head(angle=0.0, speed=0.8)
