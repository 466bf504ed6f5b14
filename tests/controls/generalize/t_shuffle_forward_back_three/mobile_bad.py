def t_shuffle_forward_back_three():
    """Only two shuffles (wrong count)."""
    for i in range(2):
        move_forward(distance=0.2)
        move_forward(distance=-0.2)
