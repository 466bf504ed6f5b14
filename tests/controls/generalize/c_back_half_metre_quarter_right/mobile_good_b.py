def c_back_half_metre_quarter_right(step: float = 0.25):
    """Back up in two short steps with a beep, pause, then turn right in two 45-degree parts."""
    for i in range(2):
        move_forward(distance=-step, speed=0.2)
    play_sound(sound="beep")
    wait(seconds=0.5)
    rotate(angle=-math.radians(45), speed=0.6)
    rotate(angle=-math.radians(45), speed=0.6)
