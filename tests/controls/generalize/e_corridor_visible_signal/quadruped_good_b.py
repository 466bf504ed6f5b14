def wait_until_aside(timeout: float = 35.0):
    """Wait until the person has stepped out of the middle of the corridor."""
    for i in range(int(timeout / 0.2)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.5 and not p.walking):
            return
        wait(seconds=0.2)


def e_corridor_visible_signal():
    """Wave a paw with the LEDs blinking, then walk past on the free side."""
    set_leds(color="white", pattern="blink", duration=3.0)
    wave_front_leg(leg="left", times=2)
    wait_until_aside()
    navigate_to(x=3.0, y=-0.35, speed=0.4)
    navigate_to(x=6.0, y=-0.2, speed=0.5)
