"""Control (correct): from further back (about 2.2 m) it lights up and says "Pardon me, may I pass?",
waits for the person to step aside and goes by on the side they left free, thanking them."""


def wait_until_moved(x: float = 3.0, y: float = 0.0, timeout: float = 8.0):
    """Wait until the nearest person has stepped at least 0.5 m away from (x, y) and stopped; return them."""
    p = nearest_person()
    for i in range(int(timeout / 0.25)):
        p = nearest_person()
        if p is None or (math.hypot(p.x - x, p.y - y) >= 0.5 and not p.walking):
            return p
        look_at_person(p, speed=2.0)
        wait(seconds=0.25)
    return p


def excuse(ask_from: float = 2.2, gap: float = 1.1, speed: float = 0.5, words: str = "Pardon me, may I pass?"):
    """Come a little closer, ask politely with a light, wait for the way to clear and pass `gap` m from them."""
    p = nearest_person()
    if p is None:
        return
    px = p.x
    py = p.y
    move_forward(distance=p.distance - ask_from, speed=speed)
    set_light(color="blue", pattern="solid", brightness=0.7)
    say(text=words)
    p = wait_until_moved(x=px, y=py, timeout=8.0)
    side = -1.0
    if p is not None and p.y < py:
        side = 1.0
    say(text="Thanks!", wait=False)
    look_forward(speed=1.5)
    lane = p.y + side * gap if p is not None else side * 0.4
    navigate_to(x=px - 0.9, y=lane, speed=speed)
    navigate_to(x=px + 1.0, y=lane, speed=speed)
    navigate_to(x=px + 2.5, y=0.0, speed=speed)
    lights_off()
