def c_thank_after_their_story(lines: int = 3):
    """Wait out their three lines, then a paw wave and a warm pink glow."""
    p = nearest_person()
    if p is None:
        return
    for i in range(lines):
        heard = listen(timeout=6.0)
    wait(seconds=3.0)
    set_leds(color="pink", pattern="solid", duration=2.0)
    wave_front_leg(leg="right", times=1)
