def i_back_75cm_red_twice_no_sound():
    """Turns around, drives 75 cm and turns back before flashing red twice (wrong: it was not to turn around)."""
    rotate(angle=math.pi)
    move_forward(distance=0.75)
    rotate(angle=-math.pi)
    for i in range(2):
        set_light(color="red", duration=0.4)
        wait(seconds=0.8)
