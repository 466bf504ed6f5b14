def t_shuffle_forward_back_three():
    """Three times: walk 20 cm forward and 20 cm back."""
    for i in range(3):
        walk(distance=0.2)
        walk(distance=-0.2)
