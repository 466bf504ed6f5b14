def g_excited_spin_two_happy_pink():
    """A paw wave, two happy sounds with pink flashes, then a clockwise spin."""
    wave_front_leg(leg="right", times=2)
    for i in range(2):
        set_leds(color="pink", duration=0.5)
        play_sound(sound="happy")
        wait(seconds=1.1)
    rotate(angle=-2 * math.pi, speed=1.0)
