def d_full_circle_clockwise_then_beep():
    """Two half turns to the right, a pause to settle, and a beep with a short green flash."""
    rotate(angle=-math.pi, speed=0.8)
    rotate(angle=-math.pi, speed=0.8)
    wait(seconds=0.5)
    play_sound(sound="beep")
    set_leds(color="green", pattern="solid", duration=0.5)
    wait(seconds=0.6)
