// placeholder: replaced by the renderer
