def g_excited_spin_two_happy_pink():
    """Two happy sounds with pink flashes, spinning clockwise with a head bob."""
    for i in range(2):
        set_light(color="pink", duration=0.5)
        play_sound(sound="happy")
        wait(seconds=1.1)
    rotate(angle=-2 * math.pi, speed=1.2)
    tilt_head(angle=-0.3)
    look_forward()
