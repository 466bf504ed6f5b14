def p_several_white_flashes_during_full_circle_right():
    """Flashes first and only then turns."""
    for i in range(5):
        set_light(color="white", duration=0.3)
        wait(seconds=0.6)
    rotate(angle=-2 * math.pi)
