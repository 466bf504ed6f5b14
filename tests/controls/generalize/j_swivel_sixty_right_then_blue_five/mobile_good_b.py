def j_swivel_sixty_right_then_blue_five():
    """A slow swivel in two halves, a pause, then five blue flashes switched by hand."""
    rotate(angle=-math.radians(30), speed=0.5)
    rotate(angle=-math.radians(30), speed=0.5)
    wait(seconds=0.5)
    for i in range(5):
        set_light(color="blue", brightness=0.8)
        wait(seconds=0.3)
        lights_off()
        wait(seconds=0.3)
