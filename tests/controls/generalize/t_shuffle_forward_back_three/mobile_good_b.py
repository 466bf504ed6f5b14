def t_shuffle_forward_back_three():
    """Slower 22 cm shuffles with short pauses."""
    for i in range(3):
        move_forward(distance=0.22, speed=0.3)
        wait(seconds=0.2)
        move_forward(distance=-0.22, speed=0.3)
        wait(seconds=0.2)
