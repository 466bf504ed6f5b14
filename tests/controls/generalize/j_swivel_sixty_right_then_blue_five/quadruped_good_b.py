def j_swivel_sixty_right_then_blue_five():
    """A slower swivel, then five longer blue flashes by hand."""
    rotate(angle=-1.05, speed=0.5)
    for i in range(5):
        set_leds(color="blue", duration=0.4)
        wait(seconds=0.7)
