def j_edge_forward_peek_left_one_and_half():
    """Forward in five short steps, a wider peek left for 1.5 s, back to centre."""
    for i in range(5):
        move_forward(distance=0.25, speed=0.2)
    pan_head(angle=0.9, speed=3.0)
    wait(seconds=1.4)
    pan_head(angle=0.0, speed=3.0)
