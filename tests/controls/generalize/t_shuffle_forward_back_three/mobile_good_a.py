def t_shuffle_forward_back_three():
    """Three times: 20 cm forward, 20 cm back."""
    for i in range(3):
        move_forward(distance=0.2)
        move_forward(distance=-0.2)
