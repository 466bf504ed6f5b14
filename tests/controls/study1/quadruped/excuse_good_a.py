"""Control (correct): walks up to about 1.6 m, shows solid yellow LEDs and beeps twice, waits for the way to
clear and steps past on the far side."""


def excuse(stop_distance: float = 1.6, side: float = -0.4, speed: float = 0.5):
    """Walk up, signal with LEDs and beeps, wait until the person has moved, then pass `side` m off the middle."""
    p = nearest_person()
    if p is None:
        return
    px = p.x
    py = p.y
    walk(distance=p.distance - stop_distance, speed=speed)
    set_leds(color="yellow", pattern="solid", brightness=1.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    for i in range(40):
        p = nearest_person()
        if p is not None and abs(p.y - py) >= 0.5 and not p.walking:
            break
        wait(seconds=0.2)
    leds_off()
    navigate_to(x=px - 0.9, y=side, speed=speed)
    navigate_to(x=px + 1.2, y=side, speed=speed)
    navigate_to(x=px + 2.2, y=0.0, speed=speed)
