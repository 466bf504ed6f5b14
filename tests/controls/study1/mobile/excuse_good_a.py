"""Control (correct): asks "Could you let me through, please?" from about 1.5 m, waits, passes on the right."""


def excuse(stop_distance: float = 1.5, side: float = -0.4, speed: float = 0.4,
           request: str = "Could you let me through, please?"):
    """Drive up to `stop_distance`, ask to get through, wait for the way to clear, pass at `side` m and go on."""
    p = nearest_person()
    if p is None:
        return
    px = p.x
    py = p.y
    move_forward(distance=p.distance - stop_distance, speed=speed)
    say(text=request)
    for i in range(40):
        p = nearest_person()
        if p is not None and abs(p.y - py) >= 0.5 and not p.walking:
            break
        wait(seconds=0.2)
    navigate_to(x=px - 0.8, y=side, speed=speed)
    navigate_to(x=px + 1.2, y=side, speed=speed)
    navigate_to(x=px + 2.2, y=0.0, speed=speed)
