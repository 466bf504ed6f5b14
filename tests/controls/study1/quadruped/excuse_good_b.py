"""Control (correct): from further back (about 2.2 m) it blinks blue, chimes and bows, waits, then sidesteps
and walks past the person on the side they left free."""


def excuse(ask_from: float = 2.2, offset: float = 0.4, speed: float = 0.5):
    """Come a little closer, ask with a blink, a chime and a bow, wait for the way to clear, and pass."""
    p = nearest_person()
    if p is None:
        return
    px = p.x
    py = p.y
    walk(distance=p.distance - ask_from, speed=speed)
    set_leds(color="blue", pattern="blink", brightness=0.8)
    play_sound(sound="chime")
    set_body_pose(pitch=0.2, speed_scale=0.6)
    set_body_pose(pitch=0.0, speed_scale=0.6)
    for i in range(40):
        p = nearest_person()
        if p is None or (math.hypot(p.x - px, p.y - py) >= 0.5 and not p.walking):
            break
        wait(seconds=0.25)
    side = -1.0
    if p is not None and p.y < py:
        side = 1.0
    set_leds(color="green", pattern="solid", brightness=0.6, duration=2.0)
    translate(forward=0.8, left=side * offset, speed=0.4)
    walk(distance=2.5, speed=speed)
    translate(forward=1.0, left=-side * offset, speed=0.4)
