def f_excuse_yourself_urgently():
    """A blinking orange light and a sad sound, then back away from them."""
    set_leds(color="orange", pattern="blink", duration=2.0)
    play_sound(sound="sad")
    wait(seconds=1.0)
    walk(distance=-1.5, speed=0.4)
